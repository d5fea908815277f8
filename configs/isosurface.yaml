# An isosurface pulled from an image volume (three Gaussian blobs on a 64³ grid, written by
# configs/data/make_data.py), its normals towards increasing values, coloured by height.
version: 1
render: {size: [560, 480], background: "#f4f4f6"}
camera: {position: [1.1, -2.3, 1.6], focal_point: [0, 0.12, 0], view_up: [0, 0, 1]}
ambient: {intensity: 0.15}
lights:
  - {name: key, type: directional, direction: [-0.6, 1, -1]}
  - {name: fill, type: directional, direction: [1, 0.2, 0.3], intensity: 0.35}
objects:
  - name: blobs
    source: {file: data/blobs.vti}
    filters:
      - contour: {array: field, values: [0.5]}
      - elevation: {low: [0, 0, -0.6], high: [0, 0, 0.6]}
    material:
      model: phong
      color: {array: elevation, cmap: coolwarm}
      ambient: 1.0
      specular: 0.4
      shininess: 32
