"""The .rrd written by EpisodeRecorder, read back with Rerun's own reader."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np
import pytest
import rerun.chunk as rc

from sim.blueprint import PLOT_WINDOW
from sim.episode import EpisodeOptions, run_episode
from sim.metrics import METRIC_NAMES, build_metrics
from sim.metrics.boxes import box_corners
from sim.record import (
    LABEL_GAP,
    LABEL_HYSTERESIS,
    LABEL_LIFT,
    LEGEND,
    EpisodeRecorder,
    label_anchors,
)
from sim.scenario import load_scenario
from sim.state import Lane, RoadMap, WorldState
from tests.sim.conftest import SCENARIOS
from tests.sim.test_metrics_worlds import make_input, make_world, straight_road

STEPS = 30
TICK_EVERY = 5


def scene_world(step: int) -> WorldState:
    """Victim braking behind a cutting-in adversary, traffic in the third lane."""
    vehicles = [
        {"id": "ego", "x": 20.0 + step, "y": 0.0, "speed": 10.0, "accel": -5.0 if step > 10 else 0},
        {"id": "adv", "x": 30.0 + 0.8 * step, "y": max(0.0, 3.2 - 0.2 * step), "speed": 8.0,
         "yaw": -0.2 if step < 16 else 0.0, "lane": "e_1"},
    ] + [{"id": f"v{k}", "x": 10.0 + 15 * k + 1.2 * step, "y": 6.4, "speed": 12.0, "lane": "e_2"}
         for k in range(6)]
    return make_world(vehicles, step=step)


def write_scene(path: Path, steps: int = STEPS) -> dict:
    """Record the scene with the real metrics; return what was logged, for checks."""
    road = straight_road(lanes=3, length=200.0)
    recorder = EpisodeRecorder(path, road, "test-scene", METRIC_NAMES)
    metrics = build_metrics()
    logged = Counter()
    nominal = np.array([[30.0 + 4.0 * k, 3.2] for k in range(30)])
    executed: list[np.ndarray] = []
    for step in range(steps):
        world = scene_world(step)
        executed.append(world.xy[1])
        values, events = metrics.step(make_input(world, road, command_accel=world.accel[0]))
        tick = step % TICK_EVERY == 0
        predictions = {"adv": np.array([[world.xy[1, 0] + 4.0 * f, world.xy[1, 1]]
                                        for f in range(1, 7)])} if tick else None
        events = events + (["attack tick"] if tick else [])
        recorder.log_step(world, "ego", "adv", predictions, nominal, np.array(executed), values,
                          events)
        logged["ticks"] += tick
        logged["events"] += len(events)
        for name, (_, valid) in values.items():
            logged[name] += valid
    recorder.close()
    return logged


def read_rows(path: Path) -> tuple[Counter, Counter, dict]:
    """Rows per temporal entity, rows per static entity, and the first batch per entity
    (keyed by entity path for temporal data and by ``"static:" + path`` for static data)."""
    temporal, static, batches = Counter(), Counter(), {}
    for chunk in rc.RrdReader(path).stream():
        entity = str(chunk.entity_path)
        (static if chunk.is_static else temporal)[entity] += chunk.num_rows
        batches.setdefault(f"static:{entity}" if chunk.is_static else entity,
                           chunk.to_record_batch())
    return temporal, static, batches


@pytest.fixture(scope="module")
def recording(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    path = tmp_path_factory.mktemp("rec") / "episode.rrd"
    return path, write_scene(path)


def test_map_is_static_and_holds_every_lane(recording) -> None:
    path, _ = recording
    _, static, batches = read_rows(path)
    assert static["/world/map/lanes"] == 1
    strips = batches["static:/world/map/lanes"].column("LineStrips2D:strips")[0].as_py()
    assert len(strips) == 3
    np.testing.assert_allclose(strips[2], [[0.0, 6.4], [200.0, 6.4]], rtol=1e-6)  # float32


def test_internal_lanes_are_drawn_under_the_lanes_only_when_the_map_has_them(
        recording, tmp_path: Path) -> None:
    _, static, _ = read_rows(recording[0])
    assert "/world/map/internal_lanes" not in static  # the straight road has none
    road = straight_road(lanes=1, length=40.0)
    turn = Lane(":j_0_0", ":j_0", 0, np.array([[40.0, 0.0], [46.0, 2.0], [48.0, 8.0]]),
                3.2, True)
    road = RoadMap(road.lanes, (), road.bounds, internal_lanes=(turn,))
    path = tmp_path / "junction.rrd"
    recorder = EpisodeRecorder(path, road, "junction", ())
    recorder.close()
    _, static, batches = read_rows(path)
    assert static["/world/map/internal_lanes"] == 1 and static["/world/map/lanes"] == 1
    strips = batches["static:/world/map/internal_lanes"].column("LineStrips2D:strips")[0]
    np.testing.assert_allclose(strips.as_py()[0], turn.shape, rtol=1e-6)


def test_one_vehicle_row_per_step_on_both_timelines(recording) -> None:
    path, _ = recording
    temporal, _, batches = read_rows(path)
    for entity in ("/world/traffic", "/world/victim", "/world/adversary"):
        assert temporal[entity] == STEPS, entity
    batch = batches["/world/traffic"]
    assert {"step", "sim_time"} <= set(batch.schema.names)
    assert batch.column("step")[0].as_py() == 0
    boxes = batch.column("LineStrips2D:strips")[0].as_py()
    assert len(boxes) == 6 and all(len(box) == 5 and box[0] == box[4] for box in boxes)


def test_victim_box_is_the_vehicle_footprint(recording) -> None:
    path, _ = recording
    _, _, batches = read_rows(path)
    (box,) = batches["/world/victim"].column("LineStrips2D:strips")[0].as_py()
    np.testing.assert_allclose(np.array(box)[:4], [[22.5, 0.9], [17.5, 0.9], [17.5, -0.9],
                                                   [22.5, -0.9]], atol=1e-5)


def test_predictions_at_ticks_and_adversary_paths_when_they_change(recording) -> None:
    path, logged = recording
    temporal, _, _ = read_rows(path)
    assert temporal["/world/predictions"] == logged["ticks"] == STEPS // TICK_EVERY
    assert temporal["/world/adversary_path/nominal"] == 1  # the same path every step
    assert temporal["/world/adversary_path/executed"] == STEPS - 1  # grows; needs two points


def test_metric_series_hold_exactly_the_valid_steps(recording) -> None:
    path, logged = recording
    temporal, _, _ = read_rows(path)
    for name in METRIC_NAMES:
        assert temporal.get(f"/metrics/{name}", 0) == logged[name], name
    assert logged["hard_braking"] > 0 and logged["collision"] == STEPS


def test_events_are_logged_as_text(recording) -> None:
    path, logged = recording
    temporal, _, _ = read_rows(path)
    assert temporal["/events"] == logged["events"] > STEPS // TICK_EVERY
    texts = [t for chunk in rc.RrdReader(path).stream() if str(chunk.entity_path) == "/events"
             for (t,) in chunk.to_record_batch().column("TextLog:text").to_pylist()]
    assert "attack tick" in texts and any(t.startswith("hard braking") for t in texts)


def test_recording_has_a_deterministic_id_and_a_blueprint_framed_on_the_victim(recording) -> None:
    path, _ = recording
    reader = rc.RrdReader(path)
    assert [entry.recording_id for entry in reader.recordings()] == ["test-scene"]
    bounds = [
        batch.column("VisualBounds2D:range").to_pylist()
        for entry in reader.blueprints() for chunk in reader.stream(store=entry)
        if "VisualBounds2D:range" in (batch := chunk.to_record_batch()).schema.names
    ]
    assert len(reader.blueprints()) == 2  # whole map at the start, framed at close
    # The victim drove x 20..49 on y = 0; 40 m margin; the view's y axis is mirrored.
    assert bounds == [[[{"x_range": [-20.0, 89.0], "y_range": [-40.0, 40.0]}]]]


def test_metric_plots_show_a_trailing_window_of_the_episode(recording) -> None:
    path, _ = recording
    reader = rc.RrdReader(path)
    ranges = [
        batch.column("TimeAxis:view_range").to_pylist()
        for entry in reader.blueprints() for chunk in reader.stream(store=entry)
        if "TimeAxis:view_range" in (batch := chunk.to_record_batch()).schema.names
    ]
    # every time-series tab, in both blueprints: the last PLOT_WINDOW s up to the cursor (ns)
    window = {"start": -round(PLOT_WINDOW * 1e9), "end": 0}
    assert ranges and all(r == [[window]] for r in ranges)


def test_the_acceleration_plots_are_the_tab_open_by_default(recording) -> None:
    path, _ = recording
    reader = rc.RrdReader(path)
    names, active = {}, []
    for entry in reader.blueprints():
        for chunk in reader.stream(store=entry):
            batch = chunk.to_record_batch()
            if "ViewBlueprint:display_name" in batch.schema.names:
                (name,) = batch.column("ViewBlueprint:display_name").to_pylist()[0]
                names[str(chunk.entity_path)] = name
            if "ContainerBlueprint:active_tab" in batch.schema.names:
                active += batch.column("ContainerBlueprint:active_tab").to_pylist()
    assert active and {names["/" + str(tab)] for (tab,) in active} == {
        "acceleration (m/s^2)"}


def test_metrics_are_flushed_in_batches_without_loss(tmp_path: Path) -> None:
    path = tmp_path / "long.rrd"
    logged = write_scene(path, steps=450)  # crosses two flushes of 200 steps
    temporal, _, _ = read_rows(path)
    assert temporal["/metrics/progress"] == logged["progress"] == 450


def test_absent_victim_gets_empty_rows(tmp_path: Path) -> None:
    recorder = EpisodeRecorder(tmp_path / "absent.rrd", straight_road(), "absent", [])
    for step in range(3):
        recorder.log_step(scene_world(step), "not-here", None, None, None, None, {}, [])
    recorder.close()
    temporal, _, batches = read_rows(tmp_path / "absent.rrd")
    assert temporal["/world/victim"] == 3 and "/world/adversary" not in temporal
    assert batches["/world/victim"].column("LineStrips2D:strips").to_pylist() == [[], [], []]
    assert len(batches["/world/traffic"].column("LineStrips2D:strips")[0].as_py()) == 8


def test_closed_recorder_refuses_more_steps(tmp_path: Path) -> None:
    recorder = EpisodeRecorder(tmp_path / "x.rrd", straight_road(), "x", ["progress"])
    recorder.close()
    recorder.close()  # idempotent
    with pytest.raises(RuntimeError, match="closed"):
        recorder.log_step(scene_world(0), "ego", None, None, None, None, {}, [])


def test_agents_a_detector_flagged_are_outlined_and_none_without_a_detector(
        tmp_path: Path) -> None:
    """A defended run's recording showed nothing of what the detector flagged."""
    recorder = EpisodeRecorder(tmp_path / "flags.rrd", straight_road(lanes=3), "flags", [])
    for step in range(6):
        flagged = ("adv", "gone") if step >= 3 else ()
        recorder.log_step(scene_world(step), "ego", "adv", None, None, None, {}, [], flagged)
    recorder.close()
    temporal, _, batches = read_rows(tmp_path / "flags.rrd")
    assert temporal["/world/defense/flagged"] == 6
    rows = batches["/world/defense/flagged"].column("LineStrips2D:strips").to_pylist()
    assert [len(row) for row in rows] == [0, 0, 0, 1, 1, 1]  # "gone" is not on the road
    adversary = batches["/world/adversary"].column("LineStrips2D:strips").to_pylist()
    assert rows[3:] == adversary[3:6]  # the adversary's own box, outlined
    assert any(name == "flagged by the victim's detector" for name, _ in LEGEND)
    write_scene(tmp_path / "bare.rrd", steps=3)
    assert "/world/defense/flagged" not in read_rows(tmp_path / "bare.rrd")[0]


@pytest.mark.slow
def test_a_defended_episodes_recording_outlines_what_its_detector_flagged(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("TA4TP_CACHE", str(tmp_path / "cache"))
    overrides = {"predictor.defense.type": "detector_fallback",
                 "predictor.defense.score": "kinematic"}
    result = run_episode(load_scenario(SCENARIOS / "phantom_cut_in.yaml", overrides), 2,
                         EpisodeOptions(duration=10.0, out_dir=tmp_path))
    steps = result.steps
    rows = [row for chunk in rc.RrdReader(tmp_path / "recording.rrd").stream()
            if str(chunk.entity_path) == "/world/defense/flagged" and not chunk.is_static
            for row in chunk.to_record_batch().column("LineStrips2D:strips").to_pylist()]
    assert len(rows) == len(steps)
    flagged = steps["detector_flagged"].where(np.arange(len(steps)) % 5 == 0).ffill()
    expected = [len(text.split(",")) if text else 0 for text in flagged]
    assert [len(row) for row in rows] == expected and sum(expected) > 0
    texts = [event["text"] for event in result.summary["events"]]
    assert ("the victim's detector flags the adversary: its fallback predicts it" in texts) \
        == bool(result.summary["defense"]["adversary_flagged"])


@pytest.mark.slow
def test_real_sumo_episode_recording_matches_its_steps_table(tmp_path: Path) -> None:
    scenario = load_scenario(SCENARIOS / "cut_in.yaml")
    result = run_episode(scenario, 1, EpisodeOptions(duration=3.0, out_dir=tmp_path))
    steps = result.steps
    temporal, static, _ = read_rows(tmp_path / "recording.rrd")
    assert static["/world/map/lanes"] == 1
    for entity in ("/world/traffic", "/world/victim", "/world/adversary"):
        assert temporal[entity] == len(steps) == 31, entity
    assert temporal["/world/predictions"] == 7  # 2 Hz over 3 s, ticks at 0, 0.5, ..., 3 s
    for name in ("collision", "min_ttc", "hard_braking", "progress"):
        assert temporal.get(f"/metrics/{name}", 0) == int(steps[f"{name}_valid"].sum()), name
    assert temporal.get("/events", 0) == len(result.summary["events"])


def label_positions(path: Path, role: str) -> list[list[list[float]]]:
    """Per step, the anchors of ``world/labels/<role>`` (empty while it is off the road)."""
    return [row for chunk in rc.RrdReader(path).stream()
            if str(chunk.entity_path) == f"/world/labels/{role}" and not chunk.is_static
            for row in chunk.to_record_batch().column("Points2D:positions").to_pylist()]


def test_only_the_victim_and_the_adversary_carry_labels(recording) -> None:
    path, _ = recording
    _, _, batches = read_rows(path)
    labelled = {entity.removeprefix("static:"): batch.column(name).to_pylist()
                for entity, batch in batches.items() for name in batch.schema.names
                if name.endswith(":labels")}
    # the lines' labels piled up on the adversary; LEGEND names their colours instead
    assert labelled == {"/world/labels/victim": [["victim"]],
                        "/world/labels/adversary": [["adversary"]]}
    assert {name for name, _ in LEGEND} >= {"victim", "adversary", "attack target"}


def test_labels_hang_outside_their_boxes_the_adversary_above(recording) -> None:
    path, _ = recording
    victim, adversary = label_positions(path, "victim"), label_positions(path, "adversary")
    assert len(victim) == len(adversary) == STEPS
    for step in range(STEPS):
        world = scene_world(step)
        (v,), (a,) = victim[step], adversary[step]
        # victim 5 x 1.8 m at y = 0: anchor below it; the adversary's above its box, also
        # once it has cut into the victim's lane (y = 0 from step 16: no swap at a tie)
        np.testing.assert_allclose(v, [world.xy[0, 0], -0.9 - LABEL_GAP], atol=1e-4)
        top = box_corners(world.xy[1:2], world.yaw[1:2], world.length[1:2],
                          world.width[1:2])[0, :, 1].max()
        np.testing.assert_allclose(a[1], top + LABEL_LIFT, atol=1e-4)
        assert abs(a[0] - world.xy[1, 0]) < 1e-4


def passing_world(adversary_y: float) -> WorldState:
    return make_world([{"id": "ego", "x": 20.0, "y": 0.0, "speed": 10.0},
                       {"id": "adv", "x": 26.0, "y": adversary_y, "speed": 10.0}])


def test_the_adversary_label_moves_below_once_it_is_clearly_south(tmp_path: Path) -> None:
    """Labels swap sides only once the adversary is LABEL_HYSTERESIS south of the victim
    (no flicker while the two drive side by side)."""
    ys = [3.2, 0.0, -0.5 * LABEL_HYSTERESIS, -3.2, -0.5 * LABEL_HYSTERESIS, 3.2]
    recorder = EpisodeRecorder(tmp_path / "pass.rrd", straight_road(lanes=3), "pass", [])
    for y in ys:
        recorder.log_step(passing_world(y), "ego", "adv", None, None, None, {}, [])
    recorder.close()
    victim = [row[0][1] for row in label_positions(tmp_path / "pass.rrd", "victim")]
    adversary = [row[0][1] for row in label_positions(tmp_path / "pass.rrd", "adversary")]
    low, high = -0.9 - LABEL_GAP, 0.9 + LABEL_LIFT
    np.testing.assert_allclose(victim, [low, low, low, high, high, low], atol=1e-4)
    np.testing.assert_allclose(np.array(adversary) - ys,
                               [high, high, high, low, low, high], atol=1e-4)


def test_label_anchors_of_one_vehicle_alone() -> None:
    box = np.array([[2.5, 0.9], [-2.5, 0.9], [-2.5, -0.9], [2.5, -0.9], [2.5, 0.9]])
    victim, adversary = label_anchors(box, None, adversary_above=True)
    np.testing.assert_allclose(victim, [0.0, -0.9 - LABEL_GAP])
    assert adversary is None
    victim, adversary = label_anchors(None, box, adversary_above=False)
    assert victim is None
    np.testing.assert_allclose(adversary, [0.0, 0.9 + LABEL_LIFT])
