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
    assert rounds == [["b", "a"], ["a", "b"], ["b", "a"], ["a", "b"], ["b", "a"]]
    # the warm-up round is dropped; each result stays with its own contender
    assert [r["s"] for r in ra] == [3.0, 6.0, 7.0, 10.0] and [r["s"] for r in rb] == [4.0, 5.0, 8.0, 9.0]


def test_an_odd_round_count_gets_one_more_so_each_goes_first_alike():
    firsts = []
    calls = []

    def contender(name):
        def run():
            if len(calls) % 2 == 0:
                firsts.append(name)
            calls.append(name)
            return 1.0
        return run

    ra, rb = _compare.alternate(contender("a"), contender("b"), rounds=3, warmup=0)
    assert len(ra) == len(rb) == 4 and firsts.count("a") == firsts.count("b") == 2
