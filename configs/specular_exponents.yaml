# The specular exponent series (Phong 1975): Phong highlights for n = 1, 2, 4 ... 256.
version: 1
render: {size: [900, 300], background: white}
camera: {position: [0, 0, 40], focal_point: [0, 0, 0], view_angle: 10.5}
ambient: {intensity: 0.2}
lights:
  - {name: key, type: directional, direction: [-0.6, -0.6, -1]}
objects:
  - name: n1
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [-9.2, 0, 0]}
    material: {model: phong, color: slategray, ambient: 1.0, diffuse: 0.8, specular: 0.8, shininess: 1}
  - name: n2
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [-6.9, 0, 0]}
    material: {model: phong, color: slategray, ambient: 1.0, diffuse: 0.8, specular: 0.8, shininess: 2}
  - name: n4
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [-4.6, 0, 0]}
    material: {model: phong, color: slategray, ambient: 1.0, diffuse: 0.8, specular: 0.8, shininess: 4}
  - name: n8
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [-2.3, 0, 0]}
    material: {model: phong, color: slategray, ambient: 1.0, diffuse: 0.8, specular: 0.8, shininess: 8}
  - name: n16
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [0.0, 0, 0]}
    material: {model: phong, color: slategray, ambient: 1.0, diffuse: 0.8, specular: 0.8, shininess: 16}
  - name: n32
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [2.3, 0, 0]}
    material: {model: phong, color: slategray, ambient: 1.0, diffuse: 0.8, specular: 0.8, shininess: 32}
  - name: n64
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [4.6, 0, 0]}
    material: {model: phong, color: slategray, ambient: 1.0, diffuse: 0.8, specular: 0.8, shininess: 64}
  - name: n128
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [6.9, 0, 0]}
    material: {model: phong, color: slategray, ambient: 1.0, diffuse: 0.8, specular: 0.8, shininess: 128}
  - name: n256
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [9.2, 0, 0]}
    material: {model: phong, color: slategray, ambient: 1.0, diffuse: 0.8, specular: 0.8, shininess: 256}
