"""The pipeline-file contract: schema (SPEC §3) and loading with located error messages."""
from pipeline.config.load import LoadedConfig, load_config
from pipeline.config.schema import PipelineConfig

__all__ = ["LoadedConfig", "PipelineConfig", "load_config"]
