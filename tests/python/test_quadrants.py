"""The sign of `slip` and `lambda0` in all four quadrants (forward and reverse, braking and
driving), and the warning when an integrated wheel spins past the declared range of `omega`,
through fmpy. References: the closed form s·(V − ω·r)/max(|V|, |ω·r|), s the direction of
travel (the sign of V, or of ω when V = 0)."""

import math

import pytest

from tire_fmu import TireFMU, selector


def travel(V, omega):
    return math.copysign(1.0, V) if V != 0.0 else math.copysign(1.0, omega)


def closed_form(V, omega, radius):
    rolling = omega * radius
    return travel(V, omega) * (V - rolling) / max(abs(V), abs(rolling))


@pytest.fixture(scope="module")
def re(fmu_path):
    with TireFMU(fmu_path, {"V": 0.0, "omega": 0.0}) as probe:
        return probe.get("re")


def steady(fmu_path, V, omega, steps=5):
    """A prescribed wheel started steady at V and ω, after `steps` ms: slip, lambda0, Fx, h."""
    with TireFMU(fmu_path, {"V": V, "omega": omega}) as tire:
        for _ in range(steps):
            assert tire.step(1e-3) == 0, tire.messages
        return tire.get("slip", "lambda0", "Fx", "h")


@pytest.mark.parametrize("V", [5.0, -5.0])
@pytest.mark.parametrize("what, factor, expected",
                         [("braking", 1.0 - 0.034, 0.034), ("driving", 1.0 + 0.034, -0.034 / 1.034)])
def test_slip_is_positive_braking_and_negative_driving_forward_and_in_reverse(fmu_path, re, V, what, factor, expected):
    omega = V / re * factor
    slip, lambda0, fx, h = steady(fmu_path, V, omega)
    assert slip == pytest.approx(expected, abs=1e-12)
    assert slip == pytest.approx(closed_form(V, omega, re), abs=1e-15)
    assert lambda0 == pytest.approx(closed_form(V, omega, h), abs=1e-15)
    assert math.copysign(1.0, lambda0) == math.copysign(1.0, expected)
    # The braking force opposes the travel, a driving one pushes along it: s·Fx·slip < 0
    # (in reverse a braking Fx is > 0: V = −5 m/s gives Fx ≈ +1160 N at slip +0.034).
    assert travel(V, omega) * fx * slip < 0.0, (fx, slip)
    if what == "braking" and V < 0:
        assert fx > 500.0


@pytest.mark.parametrize("V", [5.0, -5.0])
def test_a_locked_wheel_has_slip_one_in_both_directions(fmu_path, V):
    slip, lambda0, fx, _ = steady(fmu_path, V, 0.0)
    assert (slip, lambda0) == (1.0, 1.0)
    assert math.copysign(1.0, V) * fx < -100.0


@pytest.mark.parametrize("omega", [10.0, -10.0])
def test_a_wheel_driving_from_standstill_has_slip_minus_one(fmu_path, omega):
    slip, lambda0, fx, _ = steady(fmu_path, 0.0, omega)
    assert (slip, lambda0) == (-1.0, -1.0)
    assert math.copysign(1.0, omega) * fx > 100.0, "the force pushes the way the wheel turns"


@pytest.mark.parametrize("V", [5.0, -5.0])
@pytest.mark.parametrize("back, expected", [(0.5, 1.5), (1.0, 2.0), (2.0, 1.5)])
def test_a_wheel_spinning_against_its_travel_has_slip_between_one_and_two(fmu_path, re, V, back, expected):
    slip, _, fx, _ = steady(fmu_path, V, -back * V / re)
    assert slip == pytest.approx(expected, abs=1e-12)
    assert math.copysign(1.0, V) * fx < -100.0, "the force opposes the travel"


def test_an_integrated_wheel_spinning_past_the_declared_omega_warns_once_per_excursion(fmu_path):
    integrated = selector(fmu_path, "wheel.mode", "integrated")
    with TireFMU(fmu_path, {"wheel.mode": integrated, "Fz": 100.0, "V": 20.0}) as tire:
        declared = tire.variables["omega"]
        lo, hi = float(declared.min), float(declared.max)
        range_text = f"[{lo:g}, {hi:g}] rad/s"

        def run(inputs, until, limit=2000):
            """Steps of 1 ms until `until(omegaWheel)`; returns [(status, new messages, spin)]."""
            seen = []
            for _ in range(limit):
                before = len(tire.messages)
                tire.set_inputs(**inputs)
                status = tire.step(1e-3)
                spin = tire.get("omegaWheel")
                assert all(math.isfinite(v) for v in tire.get("Fx", "slip", "lambda0", "omegaDot", "mu"))
                seen.append((status, tire.messages[before:], spin))
                if until(spin):
                    return seen
            pytest.fail(f"omegaWheel = {tire.get('omegaWheel')} never got there")

        def crossing(seen):
            warned = [(k, s, m, w) for k, (s, m, w) in enumerate(seen) if s != 0 or m]
            assert len(warned) == 1, warned
            k, status, messages, spin = warned[0]
            assert status == 1 and spin > hi >= seen[k - 1][2], (status, spin)
            assert len(messages) == 1, messages
            level, category, text = messages[0]
            assert (level, category) == (1, "logStatusWarning")
            for part in ["omegaWheel", f"{spin!r} rad/s".replace(".0 rad/s", " rad/s"), range_text, "Td = 20000 N.m",
                         "Fz = 100 N", "V = 20 m/s"]:
                assert part in text, (part, text)
            return spin

        # Driven hard on a light load: the crossing step warns, the steps out of range do not,
        # and the spin is not limited.
        out = run({"Td": 20000.0, "Tb": 0.0}, lambda w: w > hi + 1000.0)
        first = crossing(out)
        assert out[-1][2] > first + 500.0
        # Braked back inside without a word, then out again: a second warning.
        back = run({"Td": 0.0, "Tb": 40000.0}, lambda w: w < 0.8 * hi)
        assert all(s == 0 and not m for s, m, _ in back), back
        crossing(run({"Td": 20000.0, "Tb": 0.0}, lambda w: w > hi + 1000.0))
