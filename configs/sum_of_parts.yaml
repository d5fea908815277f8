# Summing the parts: ambient + diffuse + specular = the full model, left to right.
version: 1
render: {size: [960, 280], background: "#101014"}
camera: {position: [0, 0, 15], focal_point: [0, 0, 0], view_angle: 12}
ambient: {color: white, intensity: 0.35}
lights:
  - {name: key, type: directional, direction: [-1, -1, -1.5]}
objects:
  - name: ambient
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [-4.2, 0, 0]}
    material: {model: blinn_phong, color: tomato, ambient: 1.0, diffuse: 0.0, specular: 0.0}
  - name: diffuse
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [-1.4, 0, 0]}
    material: {model: blinn_phong, color: tomato, ambient: 0.0, diffuse: 1.0, specular: 0.0}
  - name: specular
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [1.4, 0, 0]}
    material: {model: blinn_phong, color: tomato, ambient: 0.0, diffuse: 0.0, specular: 0.7, shininess: 32}
  - name: sum
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [4.2, 0, 0]}
    material: {model: blinn_phong, color: tomato, ambient: 1.0, diffuse: 1.0, specular: 0.7, shininess: 32}
