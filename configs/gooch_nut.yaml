# A CAD part in the style of Gooch et al. 1998: pyvista's nut, cleaned, normals split at
# 30-degree creases, cool-to-warm tones with a white highlight, silhouettes and crease edges.
version: 1
render: {size: [640, 480], background: white}
lights:
  - {name: key, type: directional, direction: [-1, -1, -2]}
objects:
  - name: nut
    source: {file: examples/nut.ply, package: pyvista}
    transform: {rotate: [-60, 0, 20]}
    filters:
      - clean: {}
      - normals: {crease_angle: 30, weighting: angle}
    material: {model: gooch, color: lightsteelblue, specular: 0.4, shininess: 48}
    edges: {color: "#101010", width: 1.5}
