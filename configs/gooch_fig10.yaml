# Gooch et al. 1998, Figure 10: a metal part (a capped cylinder, tilted so a cap faces the viewer)
# a) Phong-shaded, b) metal-shaded without edge lines, c) with edge lines, d) metal with the
# cool-to-warm shift. The bands run along the axis (the milling direction); the cap, whose
# normal lies along the axis, shows the mean stripe, one tone (docs/models.md#gooch_metal). One camera-frame key
# light from the right, up and in front, so the white stripe (the one facing the light) is in view.
version: 1
render: {size: [880, 320], background: white}
camera: {position: [0, 0, 10.5], focal_point: [0, 0, 0], view_angle: 30}
lights:
  - {name: key, type: directional, direction: [-0.8, -0.4, -1], frame: camera}
objects:
  - name: a-phong
    source: {primitive: cylinder, radius: 0.7, height: 2.4, direction: [0, 1, 0], resolution: 160}
    transform: {rotate: [28, 0, 0], translate: [-3.3, 0, 0]}
    material: {model: phong, color: lightsteelblue, specular: 0.8, shininess: 30, metal: true}
    edges: {silhouette: false, crease: false}
  - name: b-metal
    source: {primitive: cylinder, radius: 0.7, height: 2.4, direction: [0, 1, 0], resolution: 160}
    transform: {rotate: [28, 0, 0], translate: [-1.1, 0, 0]}
    material: {model: gooch_metal, color: lightsteelblue, axis: [0, 1, 0]}
    edges: {silhouette: false, crease: false}
  - name: c-metal-edges
    source: {primitive: cylinder, radius: 0.7, height: 2.4, direction: [0, 1, 0], resolution: 160}
    transform: {rotate: [28, 0, 0], translate: [1.1, 0, 0]}
    material: {model: gooch_metal, color: lightsteelblue, axis: [0, 1, 0]}
    edges: {width: 2}
  - name: d-metal-cool-warm
    source: {primitive: cylinder, radius: 0.7, height: 2.4, direction: [0, 1, 0], resolution: 160}
    transform: {rotate: [28, 0, 0], translate: [3.3, 0, 0]}
    material: {model: gooch_metal, color: lightsteelblue, axis: [0, 1, 0], cool_warm: true}
    edges: {width: 2}
