# Brushed metal: Ward's anisotropic lobe along the direction of maximum curvature (around the
# cylinder), computed by the curvature filter; the highlight is a long vertical streak.
version: 1
render: {size: [480, 480], background: "#e8e8ec"}
camera: {position: [0, 1.2, 7], focal_point: [0, 0, 0], view_angle: 30}
ambient: {intensity: 0.15}
lights:
  - {name: key, type: point, position: [3, 2, 4], falloff: none}
  - {name: fill, type: directional, direction: [1, -0.2, -1], intensity: 0.3}
objects:
  - name: brushed
    source: {primitive: cylinder, radius: 0.8, height: 2.4, direction: [0, 1, 0], resolution: 200, capping: false}
    filters:
      - normals: {crease_angle: 60}
      - curvature: {}
    two_sided: true
    material:
      model: anisotropic
      color: silver
      metal: true
      ambient: 1.0
      diffuse: 0.4
      specular: 0.7
      roughness: [0.05, 0.5]
      tangent: curvature
