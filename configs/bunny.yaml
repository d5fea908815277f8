# The Stanford bunny as shipped with pymeshlab, matte, key light plus a warm fill.
version: 1
render:
  size: [480, 480]
  background: [0.93, 0.93, 0.95]
ambient: {intensity: 0.1}
lights:
  - {name: key, type: directional, direction: [-0.5, -1, -1]}
  - {name: warm, type: directional, direction: [1, 0, -0.3], color: {temperature: 3000}, intensity: 0.4}
objects:
  - name: bunny
    source: {file: tests/sample_meshes/bunny.obj, package: pymeshlab}
    filters:
      - clean: {}
      - normals: {crease_angle: 180, weighting: max}
    material: {model: lambert, color: "#c8a27a", ambient: 1.0}
