# pyvista's airplane.ply seen from above (the fitted camera) under a camera-frame key light (it moves with the camera), metal highlights.
version: 1
render:
  size: [640, 400]
  background: "#dde4ee"
ambient: {intensity: 0.15}
lights:
  - {name: head, type: directional, direction: [-0.3, -0.4, -1], frame: camera}
objects:
  - name: airplane
    source: {file: examples/airplane.ply, package: pyvista}
    filters:
      - clean: {}
      - normals: {crease_angle: 45}
    material: {model: phong, color: silver, ambient: 1.0, specular: 0.8, shininess: 48, metal: true}
