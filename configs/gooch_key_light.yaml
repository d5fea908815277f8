# The paper's advice on the key light (Gooch et al. 1998, §4.2): "the light vector should be
# perpendicular to the gaze direction ... we chose to position the light up and to the right".
# Left: the camera headlight (n·l never below 0: all warm, a thin cool rim). Right: the paper's
# light, which a file with no lights gives every gooch object: the full cool-to-warm range.
version: 1
render: {size: [640, 320], background: white}
camera: {position: [0, 0, 10], focal_point: [0, 0, 0], view_angle: 30}
lights:
  - {name: headlight, type: directional, direction: [0, 0, -1], frame: camera}
  - {name: paper, type: directional, direction: [-1, -1, 0], frame: camera}
objects:
  - name: headlight
    source: {primitive: sphere, radius: 1.2, resolution: 96}
    transform: {translate: [-1.5, 0, 0]}
    lights: [headlight]
    material: {model: gooch, color: tan, specular: 0.5, shininess: 40}
  - name: paper
    source: {primitive: sphere, radius: 1.2, resolution: 96}
    transform: {translate: [1.5, 0, 0]}
    lights: [paper]
    material: {model: gooch, color: tan, specular: 0.5, shininess: 40}
