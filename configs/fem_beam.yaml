# An FEM result: a hexahedral cantilever (configs/data/make_data.py) drawn deformed and coloured
# by the magnitude of its displacement array in 12 bands; the grid becomes its outer surface.
version: 1
render: {size: [640, 400], background: white}
camera: {position: [12, -9, 5], focal_point: [-0.8, 0.5, 2.3], view_up: [0, 0, 1]}
ambient: {intensity: 0.3}
lights:
  - {name: key, type: directional, direction: [-1, 1, -1.5]}
objects:
  - name: beam
    source: {file: data/beam.vtu}
    material:
      model: lambert
      color: {array: displacement, cmap: plasma, n_colors: 12, scalar_bar: {title: "|displacement|"}}
      ambient: 1.0
    edges: {crease: true, width: 1}
