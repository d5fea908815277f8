# Falloff (docs/lights.md#point): one point light above each floor tile, with falloff none, 1/r and 1/r²
# (left to right). Light linking gives each tile its own light.
version: 1
render: {size: [900, 320], background: black}
camera: {position: [0, -7, 6], focal_point: [0, 0, 0], view_up: [0, 0, 1], view_angle: 34}
lights:
  - {name: none, type: point, position: [-3.3, 0, 0.6], falloff: none, intensity: 0.8}
  - {name: inverse, type: point, position: [0, 0, 0.6], falloff: inverse, intensity: 0.6}
  - {name: inverse_square, type: point, position: [3.3, 0, 0.6], falloff: inverse_square, intensity: 0.4}
objects:
  - name: tile_none
    source: {primitive: plane, size: 3, resolution: 64}
    transform: {translate: [-3.3, 0, 0]}
    lights: [none]
    material: {model: lambert, color: white, ambient: 0}
  - name: tile_inverse
    source: {primitive: plane, size: 3, resolution: 64}
    lights: [inverse]
    material: {model: lambert, color: white, ambient: 0}
  - name: tile_inverse_square
    source: {primitive: plane, size: 3, resolution: 64}
    transform: {translate: [3.3, 0, 0]}
    lights: [inverse_square]
    material: {model: lambert, color: white, ambient: 0}
