"""Which objects photons are shot at (tracer/photons/targets.py): CSG targets and light groups'
photons { } blocks, as POV-Ray 3.7 splits unions and groups and tests "is the object hit inside the
target" (IsObjectInCSG).  The images against POV-Ray are scenes/131_light_group_photons_block.pov
132_photons_union_target.pov and 133_photons_placed_target.pov (test_scenes, 160x120: 99.87%,
99.98% and 99.81% within 2/255, 95.9% for 133 before; POV-Ray +WT1 against +WT2: 99.85%, 100%
and 100%)."""
import numpy as np

from sdl import parse_text
from tracer import photons
from tracer.light_group import LightGroup
from tracer.photons.targets import find_targets
from tracer.prepared_scene import PreparedScene
from tracer.photons.settings import PhotonFlags

HEAD = """global_settings { photons { spacing 0.03 radius 0.25 } }
camera { location <0, 3.2, -5> look_at <0, 0.4, 0> angle 48 }
light_source { <3, 7, -2> color rgb 1.1 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } }
#declare M = texture { pigment { color rgb 0.8 } finish { diffuse 0.1 reflection 0.8 } }
"""
SPHERE = "sphere { <-0.8, 0.6, 0.5>, 0.6 "
CYLINDER = "cylinder { <0.8, 0, 0.5>, <0.8, 1.2, 0.5>, 0.4 "
MIRROR = "photons { target reflection on }"


def _prepared(body):
    ps = PreparedScene(parse_text(HEAD + body, width=8, height=6))
    photons.prepare(ps)
    return ps


def _stored(ps):
    return 0 if ps.photon_map is None else len(ps.photon_map.point)


def test_a_split_unions_members_wearing_its_texture_are_each_a_target():
    """POV-Ray 3.7.0 stores 1098 photons for either scene (povc 1104 for both, and, with one of the
    two a target, POV-Ray's counts, 619 and 437: some photons bounced between the mirrors differ).
    Before, the members wore the texture of a union that was no target, and none was stored."""
    apart = _prepared(f"{SPHERE} texture {{ M }} {MIRROR} }}\n{CYLINDER} texture {{ M }} {MIRROR} }}")
    union = _prepared(f"union {{ {SPHERE} }} {CYLINDER} }} texture {{ M }} {MIRROR} }}")
    assert len(find_targets(union)[0]) == 2
    assert _stored(union) == _stored(apart) > 1000
    assert np.array_equal(np.sort(union.photon_map.point, axis=0), np.sort(apart.photon_map.point, axis=0))


def test_a_photon_shot_at_one_member_stops_on_another():
    """Both members wear the union's texture: which target a hit is on is told by the shape hit."""
    ps = _prepared(f"union {{ {SPHERE} }} {CYLINDER} }} texture {{ M }} {MIRROR} }}")
    targets, flags = find_targets(ps)
    tex = ps.scene.objects[1].texture_id
    leaves = [child.leaf_id for child in ps.scene.objects[1].children()]
    hits = flags.on_target(np.array([tex, tex]), np.array(leaves), 0)
    assert hits.tolist() == [True, False]
    assert flags.on_target(np.array([tex, tex]), np.array(leaves), 1).tolist() == [False, True]


def test_an_unsplit_union_is_one_target():
    """One target, shot at the sphere around the union's box: POV-Ray 3.7.0 stores 1086 photons."""
    ps = _prepared(f"union {{ {SPHERE} }} {CYLINDER} }} texture {{ M }} {MIRROR} split_union off }}")
    targets, _ = find_targets(ps)
    assert len(targets) == 1 and np.allclose(targets[0].center, [-0.1, 0.6, 0.5])
    assert _stored(ps) == 1086


def test_a_light_groups_photons_block_is_read_and_given_to_its_members():
    group = f"light_group {{ light_source {{ <-3, 4, -3> rgb 0.3 }} {SPHERE} texture {{ M }} }} " \
            f"{CYLINDER} texture {{ M }} }} global_lights on photons {{ target reflection on }} }}"
    ps = _prepared(group)
    node = ps.scene.objects[1]
    assert isinstance(node, LightGroup) and node.photons == PhotonFlags(target=1.0, reflection=True)
    # split as POV-Ray splits a group: each member a target, the photons those of the two mirrors
    assert len(find_targets(ps)[0]) == 2
    assert _stored(ps) == _stored(_prepared(f"union {{ {SPHERE} }} {CYLINDER} }} texture {{ M }} {MIRROR} }}"))
    # without global_lights the global light shoots none at the group's plain members
    assert _stored(_prepared(group.replace("global_lights on", ""))) == 0


def test_a_union_inside_a_light_group_is_split_too():
    nested = f"light_group {{ union {{ {SPHERE} }} {CYLINDER} }} texture {{ M }} {MIRROR} }} global_lights on }}"
    assert len(find_targets(_prepared(nested))[0]) == 2


def test_each_placement_of_a_declared_target_is_a_target_of_its_own():
    """scenes/133's two placements of one ring (one texture id, the same shapes): POV-Ray 3.7.0
    stores 974 photons, povc 970 (551 before, when a photon reaching the first placement was taken
    to have met the second; a photon shot at one placement that meets the other first goes on in
    povc, which cannot tell them apart by the hit, and stops in POV-Ray)."""
    from pathlib import Path
    from sdl import load_scene
    ps = PreparedScene(load_scene(Path(__file__).resolve().parent.parent / "scenes" / "133_photons_placed_target.pov"))
    photons.prepare(ps)
    assert len(find_targets(ps)[0]) == 2
    assert abs(_stored(ps) - 974) <= 10
