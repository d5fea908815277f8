"""The pipeline-file contract: the schema, whose unions come from the model and light
registries, and loading with located error messages (file, line, field path); a material
given from Python, and the settings beside it, validated on their own (``material.py``).

May import: pipeline.errors, pipeline.files, pipeline.values, pipeline.lighting, pipeline.lights.
"""
from pipeline.config.load import LoadedConfig, load_config
from pipeline.config.schema import PipelineConfig

__all__ = ["LoadedConfig", "PipelineConfig", "load_config"]
