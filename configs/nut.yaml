# A machined part (pyvista's nut.ply): cleaned, normals split at its 30-degree creases,
# plastic Blinn-Phong highlights, with crease edges and silhouettes as in a technical drawing.
version: 1
render:
  size: [640, 480]
  background: white
ambient: {intensity: 0.2}
lights:
  - {name: key, type: directional, direction: [-1, -1, -2]}
  - {name: fill, type: directional, direction: [1, 0.5, -1], intensity: 0.3}
objects:
  - name: nut
    source: {file: examples/nut.ply, package: pyvista}
    transform: {rotate: [-60, 0, 20]}
    filters:
      - clean: {tolerance: 0.0}
      - normals: {crease_angle: 30, weighting: angle}
    material:
      model: blinn_phong
      color: lightsteelblue
      ambient: 1.0
      specular: 0.6
      shininess: 64
    edges: {crease: true, silhouette: true, color: "#202020", width: 1.5}
