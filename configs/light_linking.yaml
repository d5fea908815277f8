# Light linking (objects[].lights): a warm light reaches the cube alone, a cool one
# the sphere alone, the white key light both.
version: 1
render: {size: [640, 360], background: "#202020"}
camera: {position: [3, -7, 4], focal_point: [0, 0, 0], view_up: [0, 0, 1]}
ambient: {intensity: 0.1}
lights:
  - {name: key, type: directional, direction: [0.2, 1, -1], intensity: 0.6}
  - {name: warm, type: point, position: [-2, -2, 2], color: orange, falloff: inverse, intensity: 2}
  - {name: cool, type: point, position: [2.5, -2, 2], color: deepskyblue, falloff: inverse, intensity: 2}
objects:
  - name: cube
    source: {primitive: cube, size: 1.6}
    transform: {translate: [-1.3, 0, 0], rotate: [0, 0, 30]}
    lights: [key, warm]
    material: {model: phong, color: white, ambient: 1.0, specular: 0.3, shininess: 16}
  - name: sphere
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [1.3, 0, 0]}
    lights: [key, cool]
    material: {model: phong, color: white, ambient: 1.0, specular: 0.5, shininess: 32}
