"""The mutation campaign's list stays true to the code: every mistake still matches its file
exactly once (a refactor that moves a line fails here, not silently in the campaign), the mutated
Python compiles, names are unique, every mutated file says which tests cover it, and the campaign
covers every area it must."""
import importlib
from collections import Counter

from benchmarks.mistakes import KNOWN_SURVIVORS, all_mutations, check, coverage

AREAS = ["lighting", "lights", "composer", "detail", "spectral", "filters", "outputs", "hostile"]


def test_every_mutation_matches_its_file_once_and_names_its_tests():
    problems = [f"{area}: {p}" for area in AREAS for p in check.problems(importlib.import_module(f"benchmarks.mistakes.{area}"))]
    assert problems == []


def test_the_campaign_is_large_and_its_names_unique():
    mutations = all_mutations()
    assert len(mutations) >= 150
    repeated = [name for name, n in Counter(m.name for m in mutations).items() if n > 1]
    assert repeated == []
    assert set(m.path for m in mutations) <= set(coverage())
    assert KNOWN_SURVIVORS <= {m.name for m in mutations}  # each a mutation still listed


def test_every_lighting_model_and_light_kind_has_mutations_in_its_file():
    from pipeline.lighting import MODELS
    from pipeline.lights import LIGHT_TYPES

    mutated = {m.path for m in all_mutations()}
    classes = [type(model) for model in MODELS.values()] + list(LIGHT_TYPES.values())
    for cls in classes:
        path = cls.__module__.replace(".", "/") + ".py"
        assert path in mutated, f"no mutation in {path} ({cls.__name__})"
