"""The ABS demonstration's claims, checked on shortened stops (80 km/h) through fmpy."""

import pytest

from braking import peak_slip, roads, simulate_stop

START = 80.0 / 3.6


@pytest.fixture(scope="module")
def road_set(fmu_path):
    return roads(fmu_path)


@pytest.mark.parametrize("road", ["paper", "dry", "wet", "snow"])
def test_abs_beats_locked_and_nears_the_ideal(fmu_path, road_set, road):
    values = road_set[road]
    peak = peak_slip(fmu_path, values)
    assert (peak.peak_mu > peak.locked_mu).all(), "every road here has a tire curve with a peak"
    abs_run = simulate_stop(fmu_path, values, mode="abs", start_speed=START)
    locked = simulate_stop(fmu_path, values, mode="locked", start_speed=START)
    ideal = simulate_stop(fmu_path, values, mode="ideal", peak=peak, start_speed=START)
    assert abs_run.distance_m < locked.distance_m
    assert abs_run.distance_m < 1.15 * ideal.distance_m, f"ABS {abs_run.distance_m:.2f} m, ideal {ideal.distance_m:.2f} m"
    assert ideal.distance_m < locked.distance_m
    # The wheel never stays locked above the cut-off, and the ABS cycles like a real one.
    assert abs_run.longest_lock_s() <= 0.05
    assert 2.0 <= abs_run.cycles_per_s <= 20.0, abs_run.cycles_per_s
    # Without ABS it does lock.
    assert locked.longest_lock_s() > 0.5


def test_integrated_wheel_distance_does_not_depend_on_the_step(fmu_path, road_set):
    fine = simulate_stop(fmu_path, road_set["dry"], mode="abs", step_s=0.001, start_speed=START)
    coarse = simulate_stop(fmu_path, road_set["dry"], mode="abs", step_s=0.005, start_speed=START)
    assert coarse.distance_m == pytest.approx(fine.distance_m, rel=0.01)


def test_exchanging_the_spin_chatters_at_low_speed_and_the_integrated_wheel_does_not(fmu_path, road_set):
    dry = road_set["dry"]
    steady_brake = dict(mode="constant", constant_torque=400.0, start_speed=6.0, step_s=0.01)
    integrated = simulate_stop(fmu_path, dry, **steady_brake)
    exchanged = simulate_stop(fmu_path, dry, wheel="exchanged", **steady_brake)
    assert exchanged.chatter() > 0.05, "the exchanged wheel alternates step to step below 5 m/s"
    assert integrated.chatter() < 0.2 * exchanged.chatter()
    # At 1 ms the exchange is still clean: the alternation comes from the long step.
    fine = simulate_stop(fmu_path, dry, wheel="exchanged", **{**steady_brake, "step_s": 0.001})
    assert fine.chatter() < 0.1 * exchanged.chatter()


# The spread of the stop distance (100 km/h, ABS, integrated wheel) over 1, 5 and 10 ms steps,
# in % of the 1 ms stop, averaged over five start speeds 100 km/h × (1, 1 ± 0.05 %, 1 ± 0.1 %):
# the controller's decisions at step boundaries make one start speed's spread scatter by up to
# 0.6 points (wet: 0.89 to 1.53 %), so one stop says little. Measured with this procedure on
# 9d4f2c9, the last commit that stepped an integrated wheel slot by slot (the speed issue asks for
# "as today or better"): paper 2.67, dry 2.15, wet 1.36, snow 2.41.
SLOT_LIMITED_MEAN_SPREAD_PCT = {"paper": 2.67, "dry": 2.15, "wet": 1.36, "snow": 2.41}
SPREAD_SCATTER_PCT = 0.05


@pytest.mark.parametrize("road", ["paper", "dry", "wet", "snow"])
def test_the_stop_spread_over_the_step_is_no_wider_than_with_slot_by_slot_stepping(fmu_path, road_set, road):
    spreads = []
    for factor in (0.999, 0.9995, 1.0, 1.0005, 1.001):
        stops = [
            simulate_stop(fmu_path, road_set[road], mode="abs", step_s=h, start_speed=factor * 100 / 3.6).distance_m
            for h in (0.001, 0.005, 0.01)
        ]
        spreads.append(100 * (max(stops) - min(stops)) / stops[0])
    mean = sum(spreads) / len(spreads)
    assert mean <= SLOT_LIMITED_MEAN_SPREAD_PCT[road] + SPREAD_SCATTER_PCT, (road, spreads)
