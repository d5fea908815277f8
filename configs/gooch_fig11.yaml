# Gooch et al. 1998, Figure 11: a coloured object (the nut) a) Phong-shaded, b) the new model
# with highlights and the cool-to-warm shift, without edge lines, c) the same with edge lines,
# d) the paper's cheap approximation: conventional Phong shading with two coloured lights (a
# warm key from up and to the right, a cool one from the opposite side, an ambient mid tone)
# and edge lines. How
# close (d) comes to (c), in ΔE00: tests/test_gooch_figures.py measures it.
version: 1
render: {size: [960, 280], background: white}
camera: {zoom: 2.3}
ambient: {color: [0.75, 0.62, 0.95], intensity: 0.55}  # d)'s mid tone, where neither coloured light reaches
lights:
  - {name: key, type: directional, direction: [-1, -1, 0], frame: camera}
  - {name: warm, type: directional, direction: [-1, -1, 0], frame: camera, color: [1.0, 0.85, 0.45], intensity: 0.75}
  - {name: cool, type: directional, direction: [1, 1, 0], frame: camera, color: [0.35, 0.45, 1.0], intensity: 0.45}
objects:
  - name: a-phong
    source: {file: examples/nut.ply, package: pyvista}
    transform: {rotate: [-60, 0, 20], translate: [-90, 0, 0]}
    filters:
      - clean: {}
      - normals: {crease_angle: 30, weighting: angle}
    lights: [key]
    material: {model: phong, color: indianred, ambient: 0.2, specular: 0.5, shininess: 40}
    edges: {silhouette: false, crease: false}
  - name: b-gooch
    source: {file: examples/nut.ply, package: pyvista}
    transform: {rotate: [-60, 0, 20], translate: [-30, 0, 0]}
    filters:
      - clean: {}
      - normals: {crease_angle: 30, weighting: angle}
    lights: [key]
    material: {model: gooch, color: indianred, specular: 0.5, shininess: 40}
    edges: {silhouette: false, crease: false}
  - name: c-gooch-edges
    source: {file: examples/nut.ply, package: pyvista}
    transform: {rotate: [-60, 0, 20], translate: [30, 0, 0]}
    filters:
      - clean: {}
      - normals: {crease_angle: 30, weighting: angle}
    lights: [key]
    material: {model: gooch, color: indianred, specular: 0.5, shininess: 40}
    edges: {color: black}
  - name: d-phong-two-lights
    source: {file: examples/nut.ply, package: pyvista}
    transform: {rotate: [-60, 0, 20], translate: [90, 0, 0]}
    filters:
      - clean: {}
      - normals: {crease_angle: 30, weighting: angle}
    lights: [warm, cool]
    material: {model: phong, color: indianred, ambient: 1.0, specular: 0.5, shininess: 40}
    edges: {silhouette: true, crease: true}
