"""The values a pipeline file holds, parsed and checked: colours, spectra, colormaps, and
the vectors and strict base model every schema node is built from (and the row arithmetic the
float64 twins share).

- :mod:`~pipeline.values.colors`: :class:`Color`, sRGB curves, named colours, blackbodies.
- :mod:`~pipeline.values.spectra`: spectra and spectral bands (docs/README.md#spectral).
- :mod:`~pipeline.values.fluorescence`: the field ``material.fluorescence`` (its matrices are shaded in :mod:`pipeline.lighting.fluorescence`).
- :mod:`~pipeline.values.colormap`: colour by a data array through a colormap.
- :mod:`~pipeline.values.fields`: ``StrictModel``, ``Vec3``, ``Direction``, ``ColorField`` and the magnitude limits.
- :mod:`~pipeline.values.lazy_colour`: colour-science, imported on first use.
- :mod:`~pipeline.values.printable`: names as drawn and printed, control characters escaped.
- :mod:`~pipeline.values.rows`: row-wise vector arithmetic over (N, 3) arrays, shared by every float64 twin.

May import: pipeline.errors.
"""
