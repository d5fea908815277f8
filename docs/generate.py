"""Write the reference pages of docs/ from the code, so that they say what the code does:
field tables from the pipeline file's JSON Schema (its descriptions are the fields' own),
each model's and light's formulas from its module's docstring, the commands' help from
their parser, the Python API from its docstrings. ``tests/test_docs.py`` fails when a page
is out of date.

    python3 docs/generate.py
"""
from __future__ import annotations

import inspect
import json
import os
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
os.environ["COLUMNS"] = "100"  # argparse wraps its help at the terminal's width

import pipeline  # noqa: E402  (selects the off-screen window before VTK loads)
from pipeline import cli  # noqa: E402
from pipeline.config.filter_steps import FILTERS  # noqa: E402
from pipeline.config.schema import json_schema  # noqa: E402
from pipeline.detail.registry import SURFACE_INPUTS  # noqa: E402
from pipeline.lighting import MODELS  # noqa: E402
from pipeline.lights import LIGHT_TYPES  # noqa: E402
from pipeline.values.fields import StrictModel  # noqa: E402

HEADER = "<!-- Written by docs/generate.py from the code; edit the code, then run it. -->\n\n"
SCHEMA = json_schema()
DEFS = SCHEMA["$defs"]
PAGE_OF = {}  # a $defs name -> the page that documents it


def kind(prop: dict) -> str:
    """A field's type in words, from its JSON Schema."""
    if "$ref" in prop:
        name = prop["$ref"].rsplit("/", 1)[1]
        page = PAGE_OF.get(name, "pipeline-file.md")
        return f"[{name}]({page}#{name.lower()})"
    if is_colour(prop):
        return "[colour](README.md#colours)"
    for key in ("oneOf", "anyOf"):
        if key in prop:
            options = [kind(p) for p in prop[key] if p.get("type") != "null"]
            return " or ".join(dict.fromkeys(options))
    if "enum" in prop:
        return " \\| ".join(f"`{v}`" for v in prop["enum"])
    if "const" in prop:
        return f"`{prop['const']}`"
    t = prop.get("type")
    if t == "array":
        if "prefixItems" in prop:
            return f"[{', '.join(kind(p) for p in prop['prefixItems'])}]"
        if prop.get("minItems") == prop.get("maxItems") == 3:
            return "[x, y, z]"
        return f"list of {kind(prop.get('items', {}))}"
    bounds = [f"{op} {prop[key]}" for key, op in (("minimum", "≥"), ("exclusiveMinimum", ">"), ("maximum", "≤"),
                                                   ("exclusiveMaximum", "<")) if key in prop]
    return " ".join([{"number": "number", "integer": "integer", "string": "text", "boolean": "true/false"}.get(t, t or "any")]
                    + ([", ".join(bounds)] if bounds else []))


def is_colour(prop: dict) -> bool:
    """A colour field (values.fields.ColorField): its schema offers {temperature: K} among its forms."""
    return any("temperature" in option.get("properties", {}) for option in prop.get("anyOf", []))


def default(prop: dict) -> str:
    if "default" not in prop:
        return "see meaning"  # a default made per file (a list, the headlight)
    value = prop["default"]
    if isinstance(value, dict):
        return "see its fields"
    return "omitted" if value is None else f"`{json.dumps(value)}`"


def table(name: str) -> str:
    definition = DEFS[name] if name in DEFS else SCHEMA
    required = set(definition.get("required", []))
    rows = ["| field | type | default | meaning |", "|---|---|---|---|"]
    for field, prop in definition.get("properties", {}).items():
        text = "" if is_colour(prop) and str(prop.get("description", "")).startswith("sRGB-encoded colour") else prop.get("description", "")
        text = (text or "").replace("|", "\\|").replace("\n", " ")
        rows.append(f"| `{field}` | {kind(prop)} | {'required' if field in required else default(prop)} | {text} |")
    return "\n".join(rows) + "\n"


def section(name: str, title: str, text: str = "") -> str:
    return f'<a id="{name.lower()}"></a>\n### {title}\n\n' + (text.strip() + "\n\n" if text.strip() else "") + table(name) + "\n"


def docstring(obj) -> str:
    """An object's docstring for a user, a model's numpydoc parameter list (the table below it
    says the same) left out."""
    text = inspect.cleandoc(obj.__doc__ or "")
    text = re.sub(r":\w+:`~?([^`]+)`", r"`\1`", text)  # Sphinx roles read as code
    return text.split("\nParameters\n")[0].split("\n\nParameters")[0].strip()


def pipeline_file() -> str:
    out = "# The pipeline file, field by field\n\n" + (
        "Version 1, YAML or JSON. Every mapping below rejects keys it does not list; an error names the file, "
        "the line and the field path (`objects[0].material.shininess: must be >= 0`). `shadepipe schema` prints "
        "the same contract as JSON Schema, for editors. Conventions (colours, directions, the camera fit) are in "
        "[README.md](README.md); materials in [models.md](models.md), lights in [lights.md](lights.md), filters in "
        "[filters.md](filters.md).\n\n")
    out += '<a id="pipelineconfig"></a>\n### The file\n\n' + table("") + "\n"
    for name, title in (("RenderConfig", "render"), ("SpectralConfig", "render.spectral"),
                        ("FluorescenceParams", "objects[].material.fluorescence"), ("CameraConfig", "camera"),
                        ("AmbientConfig", "ambient"), ("ObjectConfig", "objects[]"), ("TransformConfig", "objects[].transform"),
                        ("EdgesConfig", "objects[].edges"), ("ColorMap", "a colour by data: {array: NAME, ...}"),
                        ("ScalarBar", "colour by data: scalar_bar"), ("TextAnnotation", "annotations[]")):
        out += section(name, f"{title} ({name})")
    out += "## Sources: `objects[].source`\n\nA primitive, built by PyVista and centred at the origin, or a mesh file.\n\n"
    for name in ("Sphere", "Cube", "Cylinder", "Cone", "Torus", "Plane", "MeshFile"):
        out += section(name, name.lower() if name != "MeshFile" else "file")
    return out


def models() -> str:
    out = "# Lighting models: `objects[].material`\n\n" + (
        "`model:` picks one; the other keys are that model's parameters. In every formula the vectors are unit "
        "length: `n` the surface normal, `l` towards the light, `v` towards the viewer; `E_i` is what light i "
        "delivers ([lights.md](lights.md)); shading is in linear RGB unless `render.color_space: display`, and "
        "only the final sum is clamped to [0, 1]. A colour may be a [colour by data](pipeline-file.md#colormap).\n\n")
    for name, model in MODELS.items():
        params = model.Params.__name__
        out += f'<a id="{params.lower()}"></a>\n## {name}\n\n' + docstring(sys.modules[type(model).__module__]) + "\n\n"
        out += f"Shaded from: {dict(each='every linked light', key='the key light', none='no light')[model.lights]}; "
        out += f"interpolations: {', '.join(model.interpolations)}.\n\n" + table(params) + "\n"
    out += f"## Surface detail: {', '.join(f'`{kind.field}`' for kind in SURFACE_INPUTS)}\n\n" + (
        "Fields of every model that reads `C_d`; how they shade is in [README.md](README.md#textures).\n\n")
    for name, title in SURFACE_DETAIL.items():
        out += section(name, title)
    return out


def lights() -> str:
    from pipeline.lights import base

    out = "# Lights: `lights[]`\n\n" + docstring(base) + "\n\n"
    for kind_name, light in LIGHT_TYPES.items():
        out += section(light.__name__, kind_name, docstring(sys.modules[light.__module__]))
    return out


def filters_page() -> str:
    datasets = ", ".join(name for name, kind in FILTERS.items() if kind.accepts_datasets)
    out = '<a id="filterstep"></a>\n# Filters: `objects[].filters`\n\n' + (
        "A list run in order, each entry a mapping with one key, the filter's name (`- clean: {}`; a bare name "
        f"works too). Filters that take any dataset ({datasets}) run on a grid or volume "
        "itself (or on a file of only lines), before the object's transform; the rest run on the surface, in world "
        "space, after it. Only surfaces are shaded, so lines a filter makes (a surface's slice, streamlines, feature "
        "edges) are drawn as tubes, and a filter that moves points (warp_by_scalar, warp_by_vector, subdivide) drops "
        "the normals they no longer fit: the object gets new ones, as one without normals does.\n\n")
    for name, kind in FILTERS.items():
        out += section(kind.params.__name__, name, docstring(kind.run).split("\n\n")[0])
    for name, title in FILTER_PARTS.items():
        out += section(name, title)
    return out


def cli_page() -> str:
    parser = cli.parser()
    verbs = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction").choices  # noqa: SLF001
    out = "# The `shadepipe` command\n\n" + docstring(cli) + "\n\n"
    for verb, sub in verbs.items():
        out += f"## {verb}\n\n```\n{sub.format_help().strip()}\n```\n\n"
    return out


def python_page() -> str:
    from pipeline.analysis import lobe, tune
    from pipeline.scene.scene import Scene

    import shadepipe

    out = "# Python\n\n" + docstring(pipeline) + "\n\n## Import\n\n" + docstring(shadepipe) + "\n\n"
    for title, obj in (("pipeline.load", pipeline.load), ("Scene", Scene), ("Scene.render", Scene.render),
                       ("Scene.plotter", Scene.plotter), ("Scene.camera", Scene.camera),
                       ("pipeline.apply_material", pipeline.apply_material),
                       ("pipeline.remove_material", pipeline.remove_material), ("pipeline.add_mesh", pipeline.add_mesh),
                       ("pipeline.render_many", pipeline.render_many), ("pipeline.tune", pipeline.tune),
                       ("pipeline.analysis.tune", tune), ("pipeline.analysis.lobe.lobe", lobe.lobe),
                       ("pipeline.PipelineError", pipeline.PipelineError), ("pipeline.Problem", pipeline.Problem),
                       ("pipeline.ShaderCompileError", pipeline.ShaderCompileError)):
        signature = "" if inspect.isclass(obj) or inspect.ismodule(obj) else str(inspect.signature(obj)).replace("'", "")
        out += f"## `{title}{signature}`\n\n{docstring(obj)}\n\n"
    return out + property_table() + impostors_section()


def impostors_section() -> str:
    """How points and lines are shaded (the module's own words)."""
    from pipeline.plotting import impostors

    return f"## Points and lines\n\n{docstring(impostors)}\n"


def property_table() -> str:
    """Which property of a PyVista actor gives which material field (the code's own table)."""
    from pipeline.plotting import actor_property as ap

    rows = "".join(f"| `{name}` | `{field}` | {ap.SET_WHEN[name][0]} |\n" for name, field in ap.PROPERTY_FIELDS.items())
    return (f"## The actor's property\n\n{docstring(ap)}\n\n| PyVista property | material field | "
            f"taken when |\n|---|---|---|\n{rows}\n")


PAGES = {"pipeline-file.md": pipeline_file, "models.md": models, "lights.md": lights, "filters.md": filters_page,
         "cli.md": cli_page, "python.md": python_page}
PAGE_OF.update({m.Params.__name__: "models.md" for m in MODELS.values()})
PAGE_OF.update({light.__name__: "lights.md" for light in LIGHT_TYPES.values()})
PAGE_OF.update({k.params.__name__: "filters.md" for k in FILTERS.values()} | {"FilterStep": "filters.md"})


def schema_groups(config, title: str) -> dict[str, str]:
    """``config``'s schema and those of its nested field groups, by name, with their titles."""
    groups = {config.__name__: title}
    for name, info in config.model_fields.items():
        for nested in getattr(info.annotation, "__args__", (info.annotation,)):
            if isinstance(nested, type) and issubclass(nested, StrictModel):
                groups |= schema_groups(nested, f"{title}.{name}")
    return groups


#: Nested field groups, each documented on the page of the fields that hold them: each surface
#: input's (pipeline.detail.registry), and each filter's (texture_map's projections, clip's cuts).
SURFACE_DETAIL = {name: title for kind in SURFACE_INPUTS for name, title in schema_groups(kind.Config, kind.field).items()}
FILTER_PARTS = {name: title for step, kind in FILTERS.items() for name, title in schema_groups(kind.params, step).items()
                if name != kind.params.__name__}
PAGE_OF.update({name: "models.md" for name in SURFACE_DETAIL} | {name: "filters.md" for name in FILTER_PARTS})


def pages() -> dict[str, str]:
    return {name: HEADER + make().rstrip() + "\n" for name, make in PAGES.items()}


if __name__ == "__main__":
    for name, text in pages().items():
        (ROOT / "docs" / name).write_text(text)
        print(f"docs/{name}: {len(text.splitlines())} lines")
