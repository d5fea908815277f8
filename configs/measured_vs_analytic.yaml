# A measured material (left: isotropic Ward tabulated in the MERL format, 90 x 90 x 180 bins)
# beside the analytic model it was tabulated from (right). The table is looked up per pixel on
# the GPU at its nearest bin; the two agree to within the table's resolution. A real MERL file
# is given as {model: measured, file: PATH} instead.
version: 1
render: {size: [640, 320], background: "#202428"}
camera: {position: [0, 0, 9], focal_point: [0, 0, 0], view_angle: 30}
lights:
  - {name: key, type: directional, direction: [-0.6, -0.6, -1]}
  - {name: rim, type: directional, direction: [1, 0.2, -0.3], intensity: 0.5}
objects:
  - name: measured
    source: {primitive: sphere, radius: 1, resolution: 128}
    transform: {translate: [-1.3, 0, 0]}
    material:
      model: measured
      tabulate: {model: anisotropic, color: [0.6, 0.62, 0.66], ambient: 0.0, diffuse: 0.5, specular: 0.6, roughness: [0.15, 0.15]}
  - name: analytic
    source: {primitive: sphere, radius: 1, resolution: 128}
    transform: {translate: [1.3, 0, 0]}
    material: {model: anisotropic, color: [0.6, 0.62, 0.66], ambient: 0.0, diffuse: 0.5, specular: 0.6, roughness: [0.15, 0.15]}
