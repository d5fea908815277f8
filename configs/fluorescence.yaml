# Fluorescence (docs/README.md#fluorescence): top row, a highlighter-like paint
# that absorbs violet and UV (320–480 nm, most at 420) and re-emits 60 % of it as
# yellow-green (500–620 nm); bottom row, a plain paint of the same daylight colour (#e4ea3a is
# the fluorescent paint's colour lit head-on by D65, computed at 1 nm). Left to right: under
# D65 the two look alike; under A (little blue to excite it) the fluorescent one loses its
# glow and turns orange; under a 365 nm UV lamp it glows while the plain one stays black.
# Shaded in 31 bands over 300–730 nm, so the UV lamp's light is rendered at all.
version: 1
render: {size: [660, 440], background: '#202020', spectral: {bands: 31, range: [300, 730]}}
camera: {position: [0, 0, 10], focal_point: [0, 0, 0], projection: parallel, parallel_scale: 2.25}
lights:
  - {name: daylight, type: directional, direction: [-0.3, -0.3, -1], color: {illuminant: D65}}
  - {name: tungsten, type: directional, direction: [-0.3, -0.3, -1], color: {illuminant: A}, intensity: 0.6}
  - name: uv_lamp
    type: directional
    direction: [-0.3, -0.3, -1]
    intensity: 0.35
    color: {spectrum: {wavelengths: [340, 365, 390], values: [0, 1, 0]}}  # a 365 nm LED
objects:
  - name: fluorescent_d65
    source: {primitive: sphere, radius: 0.95, resolution: 64}
    transform: {translate: [-2.2, 1.05, 0]}
    lights: [daylight]
    material: &fluorescent
      model: lambert
      ambient: 0
      color: {reflectance: {wavelengths: [380, 470, 500, 540, 730], values: [0.12, 0.12, 0.2, 0.55, 0.6]}}
      fluorescence:
        absorption: {wavelengths: [320, 420, 480], values: [0, 0.85, 0]}
        emission: {wavelengths: [500, 550, 620], values: [0, 1, 0]}
        quantum_yield: 0.6
  - name: fluorescent_a
    source: {primitive: sphere, radius: 0.95, resolution: 64}
    transform: {translate: [0, 1.05, 0]}
    lights: [tungsten]
    material: *fluorescent
  - name: fluorescent_uv
    source: {primitive: sphere, radius: 0.95, resolution: 64}
    transform: {translate: [2.2, 1.05, 0]}
    lights: [uv_lamp]
    material: *fluorescent
  - name: plain_d65
    source: {primitive: sphere, radius: 0.95, resolution: 64}
    transform: {translate: [-2.2, -1.05, 0]}
    lights: [daylight]
    material: &plain {model: lambert, ambient: 0, color: '#e4ea3a'}
  - name: plain_a
    source: {primitive: sphere, radius: 0.95, resolution: 64}
    transform: {translate: [0, -1.05, 0]}
    lights: [tungsten]
    material: *plain
  - name: plain_uv
    source: {primitive: sphere, radius: 0.95, resolution: 64}
    transform: {translate: [2.2, -1.05, 0]}
    lights: [uv_lamp]
    material: *plain
