# Depth distortion: interpolating in screen space is not interpolating in world space, and it
# shows on a texture. Two checkerboard floors, each one square of two triangles, seen in
# perspective: on the left the texture coordinates are interpolated linearly on the screen
# (halfway in screen space), on the right perspective-correctly (halfway in world space). The
# squares bend along the left floor's diagonal and bunch up at its far end.
version: 1
render:
  size: [480, 240]
  background: "#20242a"
camera:
  position: [0, -2.9, 1.15]
  focal_point: [0, 0.9, -0.35]
  view_up: [0, 0, 1]
  view_angle: 50
lights:
  - type: directional
    direction: [0, 0, -1]
objects:
  - name: screen
    source: {primitive: plane, size: 2, resolution: 1}
    transform: {translate: [-1.1, 0, 0]}
    interpolation_space: screen
    material:
      model: lambert
      ambient: 0
      texture: {checker: {squares: [8, 8], colors: ["#303030", ivory]}, filter: mipmap}
  - name: world
    source: {primitive: plane, size: 2, resolution: 1}
    transform: {translate: [1.1, 0, 0]}
    material:
      model: lambert
      ambient: 0
      texture: {checker: {squares: [8, 8], colors: ["#303030", ivory]}, filter: mipmap}
