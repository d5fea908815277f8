"""The pipeline-file contract: the schema, whose unions come from the model and light
registries and whose filter steps from the filter registry (filter_steps.py), and loading with
located error messages (file, line, field path); a material given from Python, and the
settings beside it, validated on their own (material.py).

May import: filters, pipeline.errors, pipeline.files, pipeline.values, pipeline.lighting, pipeline.lights.
"""
from pipeline.config.load import LoadedConfig, load_config
from pipeline.config.schema import PipelineConfig

__all__ = ["LoadedConfig", "PipelineConfig", "load_config"]
