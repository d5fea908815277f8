"""Object labels as tune writes them into file names: its trade plots and decimated meshes."""
from pipeline.analysis.file_names import file_stem
from pipeline.analysis.tune_meshes import mesh_name
from pipeline.analysis.tune_report import plot_name


def test_a_label_keeps_letters_digits_dash_and_underscore_only():
    assert file_stem("../ball 2:x*?-ok_é") == "___ball_2_x__-ok_é"
    assert file_stem("a" * 150) == "a" * 100


def test_tunes_plots_and_meshes_share_the_stem():
    assert plot_name("objects[3]") == "trade_objects_3_.png"
    assert mesh_name("my/bunny", 1200) == "my_bunny-1200.vtp"


def test_labels_that_clean_alike_get_their_index_and_stay_apart_case_blind():
    from pipeline.analysis.file_names import unique_stems

    assert unique_stems(["ball", "part a", "part/a", "cube"]) == ["ball", "part_a-1", "part_a-2", "cube"]
    assert unique_stems(["Lid", "lid"]) == ["Lid-0", "lid-1"]  # one file on a case-blind file system otherwise
    assert unique_stems(["a b", "a/b", "a_b-1"]) == ["a_b-0", "a_b-1", "a_b-1_"]
