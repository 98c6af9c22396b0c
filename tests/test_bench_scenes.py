"""The bench's generated parsing scenes draw what POV-Ray draws (their bench rows' % column
checks it at full size; this keeps the scenes' text honest at a tiny size)."""
import pytest

from compare import bench_scenes as G
from compare.metrics import difference_metrics


@pytest.mark.parametrize("include", list(G.INCLUDE_USES))
def test_include_scene_matches_povray(render_both, tmp_path, include):
    (_, _, path), = G.parsing_set(tmp_path, [], [], [include])
    ref, ours = render_both(path, 40, 30)
    assert difference_metrics(ref, ours)["pct_over_2_255"] <= 0.5, include


def test_macro_and_loop_scenes_match_povray(render_both, tmp_path):
    for _, _, path in G.parsing_set(tmp_path, [2], [200], []):
        ref, ours = render_both(path, 40, 30)
        assert difference_metrics(ref, ours)["pct_over_2_255"] <= 0.5, path.name
