# One volume, VTK's wavelet (configs/data/make_data.py: point arrays RTData and its gradient),
# three ways with PyVista's filters: left, clipped by a box (a corner cut away) and coloured by
# RTData; middle, its slice at z = 0.5 warped up by RTData (a carpet plot); right, arrows along
# the gradient, merged to a few and sized by it, with streamlines of the gradient as tubes.
version: 1
render: {size: [900, 400], background: white}
camera: {position: [0, -66, 52], focal_point: [0, 0, 0], view_up: [0, 0, 1]}
ambient: {intensity: 0.25}
lights:
  - {name: key, type: directional, direction: [-1, 1.5, -2]}
  - {name: fill, type: directional, direction: [1, 0.5, -0.5], intensity: 0.4}
objects:
  - name: clipped
    source: {file: data/wavelet.vti}
    filters:
      - clip: {box: {bounds: [0, 10, -10, 0, 0, 10]}}
    transform: {translate: [-25, 0, 0]}
    material:
      model: blinn_phong
      color: {array: RTData, cmap: coolwarm, range: [40, 270]}
      specular: 0.2
  - name: carpet
    source: {file: data/wavelet.vti}
    filters:
      - slice: {normal: z, origin: [0, 0, 0.5]}
      - warp_by_scalar: {scalars: RTData, factor: 0.03}
    transform: {translate: [0, 0, -5]}
    material:
      model: blinn_phong
      color: {array: RTData, cmap: coolwarm, range: [40, 270]}
      specular: 0.3
  - name: arrows
    source: {file: data/wavelet.vti}
    filters:
      - glyph: {geom: arrow, orient: gradient, scale: gradient, factor: 0.12, tolerance: 0.1}
    transform: {translate: [25, 0, 0]}
    material:
      model: blinn_phong
      color: {array: RTData, cmap: coolwarm, range: [40, 270]}
  - name: streamlines
    source: {file: data/wavelet.vti}
    filters:
      - streamlines: {vectors: gradient, pointa: [-8, -8, -8], pointb: [8, 8, 8], n_points: 12, radius: 0.15}
    transform: {translate: [25, 0, 0]}
    material: {model: blinn_phong, color: [0.2, 0.2, 0.2], specular: 0.5}
