# The 24 ColorChecker patches (N Ohta's reflectances) under a fluorescent FL2 lamp, shaded in 31
# bands. Remove render.spectral to see the RGB render: each patch then stands for its
# sRGB colour under D65 and the lamp for its sRGB colour, and the two differ (benchmarks/
# spectral_bench.py measures by how much, patch by patch, under A, D65 and FL2).
version: 1
render: {size: [600, 400], background: '#202020', spectral: {bands: 31}}
camera: {position: [0, 0, 10], focal_point: [0, 0, 0], projection: parallel, parallel_scale: 2.1}
lights:
  - {name: lamp, type: point, position: [0, 0, 6], color: {illuminant: FL2}}
objects:
  - name: dark_skin
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-2.625, 1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'dark skin'}}
  - name: light_skin
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-1.575, 1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'light skin'}}
  - name: blue_sky
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-0.525, 1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'blue sky'}}
  - name: foliage
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [0.525, 1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'foliage'}}
  - name: blue_flower
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [1.575, 1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'blue flower'}}
  - name: bluish_green
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [2.625, 1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'bluish green'}}
  - name: orange
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-2.625, 0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'orange'}}
  - name: purplish_blue
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-1.575, 0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'purplish blue'}}
  - name: moderate_red
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-0.525, 0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'moderate red'}}
  - name: purple
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [0.525, 0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'purple'}}
  - name: yellow_green
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [1.575, 0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'yellow green'}}
  - name: orange_yellow
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [2.625, 0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'orange yellow'}}
  - name: blue
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-2.625, -0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'blue'}}
  - name: green
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-1.575, -0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'green'}}
  - name: red
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-0.525, -0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'red'}}
  - name: yellow
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [0.525, -0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'yellow'}}
  - name: magenta
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [1.575, -0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'magenta'}}
  - name: cyan
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [2.625, -0.525, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'cyan'}}
  - name: white_9.5
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-2.625, -1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'white 9.5 (.05 D)'}}
  - name: neutral_8
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-1.575, -1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'neutral 8 (.23 D)'}}
  - name: neutral_6.5
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [-0.525, -1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'neutral 6.5 (.44 D)'}}
  - name: neutral_5
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [0.525, -1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'neutral 5 (.70 D)'}}
  - name: neutral_3.5
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [1.575, -1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'neutral 3.5 (1.05 D)'}}
  - name: black_2
    source: {primitive: plane, size: 0.95, resolution: 1}
    transform: {translate: [2.625, -1.575, 0]}
    material: {model: lambert, ambient: 0, color: {colorchecker: 'black 2 (1.5 D)'}}
