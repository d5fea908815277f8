# A spot light (30-degree half-angle, cos^8 inside the cone) on a floor and a sphere.
version: 1
render: {size: [640, 480], background: black}
camera: {position: [0, -6, 5], focal_point: [0, 0, 0.5], view_up: [0, 0, 1], view_angle: 36}
ambient: {intensity: 0.08}
lights:
  - {name: spot, type: spot, position: [1.5, -1.5, 4], direction: [-0.3, 0.3, -1], cone_angle: 30, exponent: 8, intensity: 1.4}
objects:
  - name: floor
    source: {primitive: plane, size: 8, resolution: 128}
    material: {model: lambert, color: lightgray, ambient: 1.0}
  - name: ball
    source: {primitive: sphere, radius: 0.8, resolution: 96}
    transform: {translate: [0, 0, 0.8]}
    material: {model: blinn_phong, color: cornflowerblue, ambient: 1.0, specular: 0.6, shininess: 40}
