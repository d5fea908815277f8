# The Stanford bunny (pymeshlab's) coloured by its mean curvature (the curvature filter), on a
# fixed symmetric range so that convex (red) and concave (blue) regions read at a glance.
version: 1
render: {size: [480, 480], background: white}
ambient: {intensity: 0.2}
lights:
  - {name: key, type: directional, direction: [-0.5, -1, -1]}
objects:
  - name: bunny
    source: {file: tests/sample_meshes/bunny.obj, package: pymeshlab}
    filters:
      - clean: {}
      - normals: {crease_angle: 180, weighting: max}
      - curvature: {}
    material:
      model: lambert
      color: {array: mean_curvature, cmap: coolwarm, range: [-30, 30], scalar_bar: {title: mean curvature}}
      ambient: 1.0
