# Gooch et al. 1998's metal sequence, left to right: a Phong-shaded metal cylinder; anisotropic
# metal banding without edges; with edges; with cool-to-warm tones added.
version: 1
render: {size: [800, 360], background: white}
camera: {position: [0, 0, 10], focal_point: [0, 0, 0], view_angle: 30}
ambient: {intensity: 0.15}
lights:
  - {name: key, type: directional, direction: [-1, -0.5, -1]}
objects:
  - name: phong
    source: {primitive: cylinder, radius: 0.6, height: 2.6, direction: [0, 1, 0], resolution: 160}
    transform: {translate: [-2.7, 0, 0]}
    material: {model: phong, color: lightsteelblue, ambient: 1.0, specular: 0.8, shininess: 30, metal: true}
  - name: bands
    source: {primitive: cylinder, radius: 0.6, height: 2.6, direction: [0, 1, 0], resolution: 160}
    transform: {translate: [-0.9, 0, 0]}
    material: {model: gooch_metal, color: lightsteelblue, axis: [0, 1, 0]}
    edges: {silhouette: false, crease: false}
  - name: bands-edges
    source: {primitive: cylinder, radius: 0.6, height: 2.6, direction: [0, 1, 0], resolution: 160}
    transform: {translate: [0.9, 0, 0]}
    material: {model: gooch_metal, color: lightsteelblue, axis: [0, 1, 0]}
    edges: {width: 2}
  - name: bands-cool-warm
    source: {primitive: cylinder, radius: 0.6, height: 2.6, direction: [0, 1, 0], resolution: 160}
    transform: {translate: [2.7, 0, 0]}
    material: {model: gooch_metal, color: lightsteelblue, axis: [0, 1, 0], cool_warm: true}
    edges: {width: 2}
