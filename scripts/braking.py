"""Braking scenarios on BrakeContact.fmu: roads, steady tire characteristics and stops.

Python drives the FMU through fmpy, together with the quarter car and the ABS controller.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from abs_controller import AbsController
from quarter_car import BrakeHydraulics, QuarterCar
from tire_fmu import TireFMU, selector

START_SPEED_M_S = 100.0 / 3.6
NOMINAL_LOAD_N = 3000.0


def roads(fmu_path):
    """Road conditions as FMU parameter sets."""
    linear = selector(fmu_path, "friction.law", "linear")
    exponential = selector(fmu_path, "friction.law", "exponential")
    dry = {"friction.law": exponential, "friction.mu0": 1.0, "friction.muK": 0.75, "friction.vS": 8.0}
    return {
        "paper": {"friction.law": linear, "friction.mu0": 1.0, "friction.beta": 0.005, "friction.scale": 1.0},
        "dry": {**dry, "friction.scale": 1.0},
        "wet": {**dry, "friction.scale": 0.6},
        "snow": {**dry, "friction.scale": 0.25},
    }


def free_rolling_radius(tire: TireFMU, values):
    tire.restart({**values, "omega": 0.0, "V": 0.0})
    return tire.get("re")


def steady_friction(tire: TireFMU, values, speed, slips, load=NOMINAL_LOAD_N, settle_s=0.02, dt=1e-3, signed=False):
    """|Fx|/Fz (Fx/Fz when `signed`) at each brake slip (V − ω·re)/max(V, ω·re), from the FMU
    run to steady state; slip < 0 drives."""
    base = {**values, "Fz": load, "V": speed, "Tb": 0.0, "init.steady": True}
    re = free_rolling_radius(tire, base)
    mu = []
    for s in slips:
        rolling = (1.0 - s) * speed if s >= 0 else speed / (1.0 + s)
        tire.restart({**base, "omega": rolling / re})
        samples = []
        for k in range(int(round(settle_s / dt))):
            tire.step(dt)
            if k >= int(round(0.75 * settle_s / dt)):
                samples.append(tire.get("Fx") / load if signed else tire.get("mu"))
        mu.append(float(np.mean(samples)))
    return np.array(mu)


@dataclass
class PeakSlip:
    """The slip of peak steady friction against speed, for the ideal reference."""

    speeds: np.ndarray
    slips: np.ndarray
    peak_mu: np.ndarray
    locked_mu: np.ndarray

    def at(self, speed):
        return float(np.interp(speed, self.speeds, self.slips))


def peak_slip(fmu_path, values, speeds=(2.0, 5.0, 10.0, 20.0, 30.0)):
    tire = TireFMU(fmu_path, name="sweep")
    grid = np.linspace(0.005, 0.4, 80)
    slips, peaks, locked = [], [], []
    for v in speeds:
        mu = steady_friction(tire, values, v, np.append(grid, 1.0))
        k = int(np.argmax(mu[:-1]))
        slips.append(grid[k])
        peaks.append(mu[k])
        locked.append(mu[-1])
    tire.close()
    return PeakSlip(np.array(speeds), np.array(slips), np.array(peaks), np.array(locked))


@dataclass
class StopResult:
    label: str
    time: np.ndarray
    speed: np.ndarray
    wheel_speed: np.ndarray  # ω·re
    brake_torque: np.ndarray
    slip: np.ndarray
    mu: np.ndarray
    load: np.ndarray
    distance_m: float
    stop_time_s: float
    dumps: int
    cutoff_speed_m_s: float

    @property
    def mean_decel_m_s2(self):
        return (self.speed[0] if len(self.speed) else 0.0) / self.stop_time_s

    @property
    def abs_time_s(self):
        above = self.speed > self.cutoff_speed_m_s
        return float(self.time[above][-1] - self.time[above][0]) if above.any() else 0.0

    @property
    def cycles_per_s(self):
        return self.dumps / self.abs_time_s if self.abs_time_s > 0 else 0.0

    @property
    def peak_slip(self):
        above = self.speed > self.cutoff_speed_m_s
        return float(self.slip[above].max()) if above.any() else 0.0

    def longest_lock_s(self, lock_slip=0.95):
        """The longest time the wheel stayed locked while above the cut-off speed."""
        locked = (self.slip > lock_slip) & (self.speed > self.cutoff_speed_m_s)
        longest = run = 0.0
        for k in range(1, len(self.time)):
            run = run + (self.time[k] - self.time[k - 1]) if locked[k] else 0.0
            longest = max(longest, run)
        return longest

    def chatter(self, below_m_s=5.0):
        """RMS of the step-to-step alternation of ω·re − V while cut-off < V < below_m_s: the
        signature of an unstable exchange (it alternates every communication step)."""
        d = self.wheel_speed - self.speed
        window = (self.speed > self.cutoff_speed_m_s) & (self.speed < below_m_s)
        idx = np.nonzero(window)[0]
        idx = idx[(idx > 0) & (idx < len(d) - 1)]
        if len(idx) == 0:
            return 0.0
        alternation = d[idx] - 0.5 * (d[idx - 1] + d[idx + 1])
        return float(np.sqrt(np.mean(alternation**2)))


def simulate_stop(fmu_path, road_values, mode="abs", step_s=1e-3, wheel="integrated", peak: PeakSlip | None = None,
                  start_speed=START_SPEED_M_S, end_speed=0.0, t_max=60.0, label=None, controller=None, constant_torque=0.0,
                  car=None, brake=None, tire=None, road_scale_at=None):
    """One straight-line stop from `start_speed`.

    mode:  "abs" (rule-based ABS), "locked" (full torque, no ABS), "constant" (the brake
           pressure that gives `constant_torque`, no ABS) or "ideal" (the wheel held at the
           slip of peak steady friction, needs `peak`).
    wheel: "integrated" (the FMU integrates ω) or "exchanged" (ω integrated here with explicit
           Euler and exchanged every step, the FMU in prescribed mode).
    car, brake: a QuarterCar (its speed is set to `start_speed`) and BrakeHydraulics to use.
    tire:  a TireFMU to reuse (fmi2Reset and new start values) instead of a new instance.
    road_scale_at: distance [m] -> friction.scale, for a road whose friction changes (μ-jump).
    """
    car = car or QuarterCar()
    car.speed_m_s = start_speed
    brake = brake or BrakeHydraulics()
    controller = controller or AbsController()
    prescribed = selector(fmu_path, "wheel.mode", "prescribed")
    integrated = selector(fmu_path, "wheel.mode", "integrated")
    wheel_mode = integrated if (wheel == "integrated" and mode != "ideal") else prescribed
    probe_values = {**road_values, "Fz": car.vertical_load_n, "V": start_speed, "omega": 0.0}
    reuse = tire is not None
    if reuse:
        tire.restart(probe_values)
        re0 = tire.get("re")
    else:
        probe = TireFMU(fmu_path, probe_values, name="probe")
        re0 = probe.get("re")
        probe.close()
    omega = start_speed / re0
    start_values = {**road_values, "wheel.mode": wheel_mode, "Fz": car.vertical_load_n, "V": start_speed,
                    "omega": omega, "Tb": 0.0, "init.steady": True}
    if reuse:
        tire.restart(start_values)
    else:
        tire = TireFMU(fmu_path, start_values, name=label or mode)
    inertia = tire.get("wheel.J")
    t = 0.0
    rows = []
    torque = 0.0
    while car.speed_m_s > end_speed and t < t_max:
        v = car.speed_m_s
        inputs = {"Fz": car.vertical_load_n, "V": v, "Tb": torque}
        if road_scale_at is not None:
            inputs["friction.scale"] = road_scale_at(car.distance_m)
        if mode == "ideal":
            inputs["omega"] = (1.0 - peak.at(v)) * v / tire.get("re")
        elif wheel == "exchanged":
            inputs["omega"] = omega
        tire.set_inputs(**inputs)
        tire.step(step_s)
        fx, spin, spin_accel, re, radius, slip, mu = tire.get("Fx", "omegaWheel", "omegaDot", "re", "h", "slip", "mu")
        if wheel == "exchanged" and mode != "ideal":
            omega, spin_accel = _coulomb_euler(omega, fx, radius, torque, inertia, step_s)
            spin = omega
        used = car.advance(fx, step_s)
        t += used
        if mode == "abs":
            pressure = controller.update(v, car.accel_m_s2, slip, spin_accel * re, step_s)
        elif mode == "constant":
            pressure = constant_torque / brake.gain_nm_per_bar
        else:
            pressure = controller.max_pressure_bar
        torque = brake.advance(pressure, step_s)
        rows.append((t, car.speed_m_s, spin * re, torque, slip, mu, inputs["Fz"]))
    if not reuse:
        tire.close()
    data = np.array(rows)
    return StopResult(label or mode, *data.T, distance_m=car.distance_m, stop_time_s=t,
                      dumps=controller.dumps if mode == "abs" else 0, cutoff_speed_m_s=controller.cutoff_speed_m_s)


def _coulomb_euler(omega, fx, radius, brake_torque, inertia, dt):
    """Explicit Euler of J·dω/dt = −Fx·h − Tb·sgn ω with the brake holding at ω = 0: what a
    master does when ω is integrated outside the tire and exchanged every step."""
    tire_torque = -fx * radius
    if omega == 0.0 and abs(tire_torque) <= brake_torque:
        return 0.0, 0.0
    sign = np.sign(omega) if omega != 0.0 else np.sign(tire_torque)
    accel = (tire_torque - brake_torque * sign) / inertia
    nxt = omega + dt * accel
    if omega != 0.0 and np.sign(nxt) != np.sign(omega) and abs(tire_torque) <= brake_torque:
        nxt = 0.0
    return float(nxt), float(accel)
