import numpy as np
import pytest

from services.errors import InputError
from simulation.furniture import (
    KINDS,
    RANGES,
    FurnitureDims,
    build_furniture,
    default_dims,
    dims_from_spec,
    furniture_split,
    random_furniture,
)


def test_default_dims_per_kind():
    chair, stool, sofa = (default_dims(k) for k in KINDS)
    assert 0.42 <= chair.seat_width <= 0.55 and chair.back_height > 0 and chair.arm_height == 0
    assert 0.33 <= stool.seat_width <= 0.45 and stool.back_height == 0 and stool.round_seat
    assert 1.2 <= sofa.seat_width <= 2.2 and 0.55 <= sofa.seat_depth <= 0.7 and sofa.arm_height > 0
    for d in (chair, stool, sofa):
        assert 0.35 <= d.seat_height <= 0.60
    with pytest.raises(ValueError):
        default_dims("table")


@pytest.mark.parametrize("kind", KINDS)
def test_seat_target_geometry(kind):
    f = build_furniture(kind)
    d = f.dims
    s = f.seat
    assert s.center == (0.0, 0.0, d.seat_height)
    assert s.facing == (1.0, 0.0)
    assert s.front_offset == pytest.approx(d.seat_depth / 2)
    assert s.sit_target()[2] == pytest.approx(d.seat_height + 0.05)
    # the seat top is the highest surface straight above the seat centre: nothing
    # else of the object lies over the seat area
    top = max(p.z_range[1] for p in f.parts if p.name in ("seat", "cushion"))
    assert top == pytest.approx(d.seat_height)
    for p in f.parts:
        if p.name in ("seat", "cushion"):
            continue
        lo, hi = p.corners().min(axis=0), p.corners().max(axis=0)
        over_seat = (lo[0] < d.seat_depth / 2 - 1e-6 and hi[0] > -d.seat_depth / 2 + 1e-6
                     and lo[1] < d.seat_width / 2 - 1e-6 and hi[1] > -d.seat_width / 2 + 1e-6)
        if over_seat:
            assert hi[2] <= d.seat_height - 1e-6, p.name
    # the backrest (if any) is behind the seat
    for p in f.parts:
        if p.name == "back":
            assert p.corners()[:, 0].max() <= -d.seat_depth / 2 + 1e-9
    # posing moves the seat with the object
    w = s.posed((2.0, 1.0, 0.0), 90.0)
    assert w.center[0] == pytest.approx(2.0) and w.center[1] == pytest.approx(1.0)
    assert w.facing[0] == pytest.approx(0.0, abs=1e-9) and w.facing[1] == pytest.approx(1.0)
    assert w.front_center[1] == pytest.approx(1.0 + d.seat_depth / 2)


@pytest.mark.parametrize("kind", KINDS)
def test_parts_are_convex_primitives(kind):
    f = build_furniture(kind)
    assert len(f.parts) >= 5
    for p in f.parts:
        assert p.shape in ("box", "cylinder")
        assert all(h > 0 for h in p.half_extents)
        m = p.mesh()
        assert m.is_convex and m.is_watertight and m.volume > 0
        g = p.mjcf()
        assert g["type"] == p.shape and len(g["quat"]) == 4
    assert f.visual.faces.shape[0] == sum(len(p.mesh().faces) for p in f.parts)
    lo, hi = f.bounds()
    assert lo[2] == pytest.approx(0.0)  # stands on the floor
    corners = f.bounding_box_corners()
    assert corners.shape == (8, 3)
    assert np.allclose(corners.min(axis=0), lo) and np.allclose(corners.max(axis=0), hi)
    fp = f.footprint()
    assert fp.shape[1] == 2 and len(fp) >= 4
    # counter-clockwise
    area = 0.5 * np.sum(fp[:, 0] * np.roll(fp[:, 1], -1) - np.roll(fp[:, 0], -1) * fp[:, 1])
    assert area > 0


def test_chair_with_and_without_back_and_arms():
    base = default_dims("chair")
    names = {p.name for p in build_furniture("chair", base.replace(back_height=0.0)).parts}
    assert "back" not in names and not any(n.startswith("arm") for n in names)
    names = {p.name for p in build_furniture("chair", base.replace(arm_height=0.22)).parts}
    assert {"back", "arm_l", "arm_r"} <= names
    square = build_furniture("stool", default_dims("stool").replace(round_seat=False, seat_depth=0.36))
    assert square.parts[0].shape == "box"


def test_dims_from_spec_merges_and_checks():
    d = dims_from_spec("sofa", {"seat_height": 0.4, "arm_height": 0, "back_height": None})
    assert d.seat_height == 0.4 and d.arm_height == 0.0 and d.back_height == default_dims("sofa").back_height
    assert "arm_l" not in {p.name for p in build_furniture("sofa", d).parts}
    with pytest.raises(InputError) as e:
        dims_from_spec("chair", {"seat_height": 0.05}, loc=["scene", "objects", 2, "dims"])
    assert e.value.loc == ["scene", "objects", 2, "dims", "seat_height"]


def test_random_furniture_in_ranges():
    rng = np.random.default_rng(3)
    seen_back = seen_noback = seen_arms = 0
    for _ in range(300):
        kind, d = random_furniture(rng)
        r = RANGES[kind]
        for name in ("seat_height", "seat_width", "seat_depth"):
            assert r[name][0] <= getattr(d, name) <= r[name][1]
        assert 0.35 <= d.seat_height <= 0.60
        if kind == "chair":
            seen_back += d.back_height > 0
            seen_noback += d.back_height == 0
            seen_arms += d.arm_height > 0
        build_furniture(kind, d)
    assert seen_back and seen_noback and seen_arms


def test_split_deterministic_and_disjoint():
    a = furniture_split("train", 30, seed_base=7)
    b = furniture_split("train", 30, seed_base=7)
    assert a == b
    assert furniture_split("train", 10, seed_base=7) == a[:10]
    test = furniture_split("test", 10, seed_base=7)
    assert {s.dims for s in a}.isdisjoint({s.dims for s in test})
    assert [s.kind for s in a[:6]] == ["chair", "stool", "sofa"] * 2
    assert furniture_split("train", 5, seed_base=8) != a[:5]
    sofas = furniture_split("test", 4, kind="sofa")
    assert all(s.kind == "sofa" for s in sofas)
    with pytest.raises(ValueError):
        furniture_split("val", 3)
    assert isinstance(a[0].build().dims, FurnitureDims)


def test_part_counts_fit_training_geom_slots():
    # training/tasks/sit.py gives every env model fixed slots: 14 boxes, 6 cylinders
    for split in ("train", "test"):
        for kind in KINDS:
            for s in furniture_split(split, 40, kind=kind):
                shapes = [p.shape for p in s.build().parts]
                assert shapes.count("box") <= 14 and shapes.count("cylinder") <= 6
