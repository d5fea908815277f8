# Terrain coloured by its height (PyVista's random hills, written by configs/data/make_data.py),
# lit by a low sun, with a scalar bar of the unlit colormap.
version: 1
render: {size: [640, 480], background: white}
camera: {position: [0, -32, 30], focal_point: [0, 9, 1], view_up: [0, 0, 1]}
ambient: {intensity: 0.25}
lights:
  - {name: sun, type: directional, direction: [1, 0.6, -0.8]}
objects:
  - name: hills
    source: {file: data/hills.vtp}
    filters:
      - normals: {crease_angle: 180}
    material:
      model: blinn_phong
      color: {array: height, cmap: gist_earth, scalar_bar: {title: height}}
      ambient: 1.0
      specular: 0.15
      shininess: 16
