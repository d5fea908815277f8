# Metal vs plastic: the same gold sphere with a white (plastic) highlight
# and with a highlight in its own colour (metal: true sets specular_color to color).
version: 1
render: {size: [640, 320], background: "#e8e8ec"}
camera: {position: [0, 0, 9], focal_point: [0, 0, 0], view_angle: 30}
ambient: {intensity: 0.2}
lights:
  - {name: key, type: directional, direction: [-0.5, -0.7, -1]}
objects:
  - name: plastic
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [-1.3, 0, 0]}
    material: {model: blinn_phong, color: goldenrod, ambient: 1.0, diffuse: 0.7, specular: 0.9, shininess: 48}
  - name: metal
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [1.3, 0, 0]}
    material: {model: blinn_phong, color: goldenrod, ambient: 1.0, diffuse: 0.4, specular: 1.0, shininess: 48, metal: true}
