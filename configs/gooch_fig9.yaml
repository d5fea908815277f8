# Gooch et al. 1998, Figure 9: coloured spheres Phong-shaded with edge lines and highlights (top),
# the same spheres with the paper's hue and luminance shift (bottom). The paper's notes, tested on
# pixels in tests/test_gooch_figures.py: the violet Phong sphere's shadowed side is as dark as its
# edge line, which vanishes, while the Gooch violet keeps it; the white Phong sphere's highlight
# is lost in its saturated white, while the Gooch white sphere's shows against its yellow tone.
# The Gooch spheres keep their colour names (tone_space: display, the default). Phong's light
# comes from up and to the right and a little from the front, as a conventional key light;
# Gooch's from up and to the right, perpendicular to the gaze (the paper's advice).
version: 1
render: {size: [960, 360], background: white}
camera: {position: [0, 0, 12.5], focal_point: [0, 0, 0], view_angle: 30}
lights:
  - {name: key, type: directional, direction: [-1, -1, -1.2], frame: camera}
  - {name: paper, type: directional, direction: [-1, -1, 0], frame: camera}
objects:
  - name: phong-violet
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [-5.0, 1.1, 0]}
    lights: [key]
    material: {model: phong, color: darkviolet, specular: 0.6, shininess: 30}
    edges: {silhouette: true, width: 2}
  - name: phong-red
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [-3.0, 1.1, 0]}
    lights: [key]
    material: {model: phong, color: firebrick, specular: 0.6, shininess: 30}
    edges: {silhouette: true, width: 2}
  - name: phong-orange
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [-1.0, 1.1, 0]}
    lights: [key]
    material: {model: phong, color: darkorange, specular: 0.6, shininess: 30}
    edges: {silhouette: true, width: 2}
  - name: phong-green
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [1.0, 1.1, 0]}
    lights: [key]
    material: {model: phong, color: forestgreen, specular: 0.6, shininess: 30}
    edges: {silhouette: true, width: 2}
  - name: phong-blue
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [3.0, 1.1, 0]}
    lights: [key]
    material: {model: phong, color: royalblue, specular: 0.6, shininess: 30}
    edges: {silhouette: true, width: 2}
  - name: phong-white
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [5.0, 1.1, 0]}
    lights: [key]
    material: {model: phong, color: white, specular: 0.6, shininess: 30}
    edges: {silhouette: true, width: 2}
  - name: gooch-violet
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [-5.0, -1.1, 0]}
    lights: [paper]
    material: {model: gooch, color: darkviolet, specular: 0.6, shininess: 30}
    edges: {width: 2}
  - name: gooch-red
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [-3.0, -1.1, 0]}
    lights: [paper]
    material: {model: gooch, color: firebrick, specular: 0.6, shininess: 30}
    edges: {width: 2}
  - name: gooch-orange
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [-1.0, -1.1, 0]}
    lights: [paper]
    material: {model: gooch, color: darkorange, specular: 0.6, shininess: 30}
    edges: {width: 2}
  - name: gooch-green
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [1.0, -1.1, 0]}
    lights: [paper]
    material: {model: gooch, color: forestgreen, specular: 0.6, shininess: 30}
    edges: {width: 2}
  - name: gooch-blue
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [3.0, -1.1, 0]}
    lights: [paper]
    material: {model: gooch, color: royalblue, specular: 0.6, shininess: 30}
    edges: {width: 2}
  - name: gooch-white
    source: {primitive: sphere, radius: 0.9, resolution: 96}
    transform: {translate: [5.0, -1.1, 0]}
    lights: [paper]
    material: {model: gooch, color: white, specular: 0.6, shininess: 30}
    edges: {width: 2}
