"""A quarter car for braking: one wheel's share of the mass, with load transfer.

    m·dV/dt = Fx                      (Fx < 0 when braking, ISO 8855)
    Fz      = m·g − k·m·ax, lagged    (a front wheel gains load while the car decelerates)

k = h_cg/L is the load-transfer factor, applied to the quarter car's own mass m, with CG height
h_cg and wheelbase L (default h_cg = 0.55 m, L = 2.6 m, so k ≈ 0.21). The transfer passes a
first-order lag for the pitch motion of the body.
"""

from dataclasses import dataclass
import math


@dataclass
class QuarterCar:
    mass_kg: float = 350.0
    gravity_m_s2: float = 9.81
    cg_height_m: float = 0.55
    wheelbase_m: float = 2.6
    pitch_time_constant_s: float = 0.05

    speed_m_s: float = 0.0
    distance_m: float = 0.0
    accel_m_s2: float = 0.0
    transfer_n: float = 0.0

    @property
    def static_load_n(self):
        return self.mass_kg * self.gravity_m_s2

    @property
    def vertical_load_n(self):
        return self.static_load_n + self.transfer_n

    def advance(self, fx_n, dt):
        """Integrates the speed and distance over dt with the tire force held; stops at V = 0.

        Returns the time actually used (less than dt when the car comes to rest)."""
        self.accel_m_s2 = fx_n / self.mass_kg
        used = dt
        if self.speed_m_s + self.accel_m_s2 * dt <= 0.0 and self.accel_m_s2 < 0.0:
            used = -self.speed_m_s / self.accel_m_s2
        self.distance_m += self.speed_m_s * used + 0.5 * self.accel_m_s2 * used * used
        self.speed_m_s = max(self.speed_m_s + self.accel_m_s2 * used, 0.0)
        k = self.cg_height_m / self.wheelbase_m
        target = -k * self.mass_kg * self.accel_m_s2
        self.transfer_n += (target - self.transfer_n) * (1.0 - math.exp(-dt / self.pitch_time_constant_s))
        return used


@dataclass
class BrakeHydraulics:
    """Brake pressure to torque: gain, a first-order lag, and the torque limit."""

    gain_nm_per_bar: float = 20.0
    time_constant_s: float = 0.010
    max_torque_nm: float = 2000.0
    torque_nm: float = 0.0

    def advance(self, pressure_bar, dt):
        target = min(max(pressure_bar, 0.0) * self.gain_nm_per_bar, self.max_torque_nm)
        self.torque_nm += (target - self.torque_nm) * (1.0 - math.exp(-dt / self.time_constant_s))
        return self.torque_nm
