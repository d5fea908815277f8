# Gooch et al. 1998, the paper's comparison: coloured spheres Phong-shaded (top row) beside the
# same spheres Gooch-shaded (bottom row), black edges and white highlights on both. Phong's
# shadowed side goes dark and hides the shape; Gooch's cool-to-warm tones keep it readable.
version: 1
render: {size: [720, 480], background: white}
camera: {position: [0, 0, 13], focal_point: [0, 0, 0], view_angle: 30}
ambient: {intensity: 0.1}
lights:
  - {name: key, type: directional, direction: [-1, -1.2, -1.5]}
objects:
  - name: phong-red
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [-2.4, 1.2, 0]}
    material: {model: phong, color: indianred, ambient: 1.0, specular: 0.5, shininess: 40}
    edges: {silhouette: true, width: 2}
  - name: phong-green
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [0, 1.2, 0]}
    material: {model: phong, color: mediumseagreen, ambient: 1.0, specular: 0.5, shininess: 40}
    edges: {silhouette: true, width: 2}
  - name: phong-blue
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [2.4, 1.2, 0]}
    material: {model: phong, color: cornflowerblue, ambient: 1.0, specular: 0.5, shininess: 40}
    edges: {silhouette: true, width: 2}
  - name: gooch-red
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [-2.4, -1.2, 0]}
    material: {model: gooch, color: indianred, specular: 0.5, shininess: 40}
    edges: {width: 2}
  - name: gooch-green
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [0, -1.2, 0]}
    material: {model: gooch, color: mediumseagreen, specular: 0.5, shininess: 40}
    edges: {width: 2}
  - name: gooch-blue
    source: {primitive: sphere, radius: 1, resolution: 96}
    transform: {translate: [2.4, -1.2, 0]}
    material: {model: gooch, color: cornflowerblue, specular: 0.5, shininess: 40}
    edges: {width: 2}
