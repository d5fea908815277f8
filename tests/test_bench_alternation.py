"""The side-by-side benchmarks race fairly: each contender goes first in half the rounds."""
import importlib.util

from tests.conftest import ROOT

_spec = importlib.util.spec_from_file_location("_compare", ROOT / "benchmarks" / "_compare.py")
_compare = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_compare)


def test_alternate_swaps_who_goes_first_and_keeps_results_paired():
    calls = []

    def contender(name):
        def run():
            calls.append(name)
            return float(len(calls))
        return run

    ra, rb = _compare.alternate(contender("a"), contender("b"), rounds=4, warmup=1)
    rounds = [calls[i:i + 2] for i in range(0, len(calls), 2)]
    assert rounds == [["a", "b"], ["b", "a"], ["a", "b"], ["b", "a"], ["a", "b"]]
    # the warm-up round is dropped; each result stays with its own contender
    assert [r["s"] for r in ra] == [4.0, 5.0, 8.0, 9.0] and [r["s"] for r in rb] == [3.0, 6.0, 7.0, 10.0]
