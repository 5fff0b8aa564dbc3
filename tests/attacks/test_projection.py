import numpy as np
import torch
from hypothesis import given, settings
from hypothesis import strategies as st

from attacks.constraints import build_constraints, is_feasible
from attacks.projection import clip_to_radius, project
from tests.attacks.helpers import BOUNDS, curved_histories


def _case(seed: int, B: int, P: int, scale: float, frozen_p: float = 0.0):
    rng = np.random.default_rng(seed)
    nominal = torch.tensor(curved_histories(rng, B, P))
    frozen = torch.tensor(rng.uniform(size=(B, P)) < frozen_p)
    c = build_constraints(nominal, 0.5, BOUNDS, frozen=frozen)
    candidate = torch.tensor(rng.normal(0.0, scale, size=(B, P, 2)))
    return c, candidate


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 100_000),
    P=st.integers(4, 8),
    scale=st.floats(0.01, 3.0),
    frozen_p=st.sampled_from([0.0, 0.3]),
)
def test_projection_from_zero_always_feasible(seed, P, scale, frozen_p):
    c, candidate = _case(seed, 4, P, scale, frozen_p)
    delta, theta = project(c, torch.zeros_like(candidate), candidate)
    assert is_feasible(c, delta).all()
    assert torch.all((theta >= 0) & (theta <= 1))
    assert torch.all(delta[c.frozen] == 0)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 100_000), scale=st.floats(0.01, 2.0))
def test_projection_from_feasible_anchor_always_feasible(seed, scale):
    c, candidate = _case(seed, 4, 6, scale)
    anchor, _ = project(c, torch.zeros_like(candidate), 0.5 * candidate)
    step = torch.tensor(np.random.default_rng(seed + 1).normal(0.0, scale, size=candidate.shape))
    delta, theta = project(c, anchor, anchor + step)
    assert is_feasible(c, delta).all()
    assert torch.all((theta >= 0) & (theta <= 1))


def test_feasible_candidate_is_kept_whole():
    c, candidate = _case(5, 3, 6, 0.01)
    assert is_feasible(c, candidate).all()
    delta, theta = project(c, torch.zeros_like(candidate), candidate)
    assert torch.equal(delta, candidate)
    assert torch.all(theta == 1)


def test_radius_clip_is_exact_projection_on_the_disk():
    c, _ = _case(6, 1, 6, 1.0)
    delta = torch.zeros(1, 6, 2, dtype=torch.float64)
    delta[0, 2] = torch.tensor([3.0, 4.0])
    clipped = clip_to_radius(c, delta)
    assert torch.allclose(clipped[0, 2], torch.tensor([0.6, 0.8], dtype=torch.float64), atol=1e-5)
    assert torch.linalg.norm(clipped[0, 2]) <= 1.0


def test_dead_end_falls_back_to_a_feasible_scaled_step():
    # a straight 10 m/s track; the candidate bends the middle states hard so the
    # greedy pass moves old states, after which newer jerks cannot be met
    t = np.arange(6) * 0.5
    nominal = torch.tensor(np.stack([10 * t, 0 * t], -1)[None])
    c = build_constraints(nominal, 0.5, {"lat_acc": (-4.0, 4.0), "lat_jerk": (-8.0, 8.0)})
    candidate = torch.tensor([[[0, 0], [0, 0.4], [0, 0.9], [0, -0.9], [0, 0.9], [0, 0]]],
                             dtype=torch.float64)
    delta, theta = project(c, torch.zeros_like(candidate), candidate)
    assert is_feasible(c, delta).all()
    assert theta.max() > 0  # something of the step survives


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000), scale=st.floats(0.1, 2.0))
def test_projection_respects_corridor_and_obstacles(seed, scale):
    import shapely

    from attacks.constraints import Corridor, Obstacles
    from attacks.feasibility import check_trajectories

    rng = np.random.default_rng(seed)
    t = np.arange(6) * 0.5
    nominal = torch.tensor(np.stack([10 * t, 0.2 * t], -1)[None].repeat(2, 0))
    corridor = Corridor(torch.tensor([[[[-10.0, 0.0], [40.0, 0.0]]]] * 2),
                        torch.tensor([[0.9]] * 2))
    box = [[9.0, -2.0], [11.0, -2.0], [11.0, -0.5], [9.0, -0.5]]
    obstacles = Obstacles(torch.tensor([[box]] * 2), torch.tensor([[True]] * 2), 0.2)
    c = build_constraints(nominal, 0.5, BOUNDS, corridor=corridor, obstacles=obstacles)
    candidate = torch.tensor(rng.normal(0.0, scale, size=(2, 6, 2)))
    delta, _ = project(c, torch.zeros_like(candidate), candidate)
    assert is_feasible(c, delta).all()
    lane = shapely.LineString([(-10, 0), (40, 0)]).buffer(0.9, quad_segs=64)
    report = check_trajectories(
        nominal.numpy(), (nominal + delta).numpy(), 0.5, 1.0, c.quantities,
        c.kin_lo.numpy(), c.kin_hi.numpy(), corridors=[lane, lane],
        corridor_slack=c.corridor_slack.numpy(), obstacles=[[shapely.Polygon(box)]] * 2,
        obstacle_need=c.obstacle_need.numpy(),
    )
    assert report.pass_rate == 1.0, report.failures
