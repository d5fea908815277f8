# A textured mesh under Phong (left) and Gooch (right): the bunny with a checker projected
# around its vertical axis (texture_map cylinder), C_d = texel × color for both models.
version: 1
render:
  size: [480, 240]
  background: [0.93, 0.93, 0.95]
camera:
  view: xy
  zoom: 1.7
lights:
  - {name: key, type: directional, direction: [-0.5, -1, -1]}
objects:
  - name: phong
    source: {file: tests/sample_meshes/bunny.obj, package: pymeshlab}
    transform: {translate: [-0.65, 0, 0]}
    filters:
      - clean: {}
      - normals: {crease_angle: 180, weighting: max}
      - texture_map: {cylinder: {}}
    material:
      model: phong
      specular: 0.3
      texture: {checker: {squares: [12, 8], colors: ["#7a4e2d", "#e8d8b0"]}}
  - name: gooch
    source: {file: tests/sample_meshes/bunny.obj, package: pymeshlab}
    transform: {translate: [0.03, 0, 0]}
    filters:
      - clean: {}
      - normals: {crease_angle: 180, weighting: max}
      - texture_map: {cylinder: {}}
    lights: [key]
    material:
      model: gooch
      texture: {checker: {squares: [12, 8], colors: ["#7a4e2d", "#e8d8b0"]}}
