# The FEM cantilever of fem_beam.yaml (configs/data/make_data.py) coloured by its displacement on
# a log scale: three decades in 9 bands, the clamped end (below 0.01, zero included) in a
# below-range colour; a vertical scalar bar and a title annotation.
version: 1
render: {size: [640, 400], background: white}
camera: {position: [12, -9, 5], focal_point: [-0.8, 0.5, 2.3], view_up: [0, 0, 1]}
ambient: {intensity: 0.3}
lights:
  - {name: key, type: directional, direction: [-1, 1, -1.5]}
annotations:
  - {text: "Cantilever: displacement magnitude, log scale", position: upper_edge, size: 20}
objects:
  - name: beam
    source: {file: data/beam.vtu}
    material:
      model: lambert
      ambient: 1.0
      color:
        array: displacement
        cmap: viridis
        log_scale: true
        range: [0.0025, 2.5]
        n_colors: 9
        below_color: "#c0c0c0"
        scalar_bar: {title: displacement, vertical: true, position: [0.86, 0.15], height: 0.65, fmt: "%.3g", n_labels: 4}
    edges: {crease: true, width: 1}
