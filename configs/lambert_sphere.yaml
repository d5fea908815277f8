# The simplest lit scene: a matte sphere under one directional light and a little ambient.
version: 1
render:
  size: [480, 360]
  background: "#20242a"
camera:
  position: [0, 0, 5]
  focal_point: [0, 0, 0]
ambient: {color: white, intensity: 0.15}
lights:
  - name: key
    type: directional
    direction: [-1, -1, -1]
objects:
  - name: ball
    source: {primitive: sphere, radius: 1, resolution: 96}
    material: {model: lambert, color: tan, ambient: 1.0, diffuse: 1.0}
