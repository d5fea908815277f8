# Negative lights: the right sphere has a second, negative light that darkens its
# lower-right side (subtracting before the final clamp); the left one has the key light alone.
version: 1
render: {size: [640, 320], background: white}
camera: {position: [0, 0, 9], focal_point: [0, 0, 0]}
ambient: {intensity: 0.3}
lights:
  - {name: key, type: directional, direction: [-0.3, -0.5, -1]}
  - {name: shadow, type: directional, direction: [-1, 1, -0.3], intensity: -0.6}
objects:
  - name: key_only
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [-1.3, 0, 0]}
    lights: [key]
    material: {model: lambert, color: khaki, ambient: 1.0}
  - name: with_negative
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [1.3, 0, 0]}
    material: {model: lambert, color: khaki, ambient: 1.0}
