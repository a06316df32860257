"""A rule-based ABS with build-up, hold and dump phases, on wheel-deceleration and slip
thresholds (the classic structure of production logic, simplified).

- build-up: the pressure rises, fast until the first dump, then slowly;
- dump:     past the peak of the tire curve the tire torque cannot grow with the brake
            torque, and the wheel decelerates much harder than the car. When the wheel's
            circumferential deceleration exceeds the car's by `relative_decel_threshold` with
            a slip above `slip_min`, or the slip passes `slip_max`, the pressure falls. The slip at that moment is
            remembered as the estimate of the peak slip;
- hold:     once the wheel re-accelerates faster than the car by `relative_accel_threshold`,
            the pressure is held until the slip is back under `reapply_fraction` of the peak
            estimate, or for `max_hold` at most; then the slow build-up starts the next cycle.
Below `cutoff_speed` the ABS hands over to full pressure, as production systems do.
The controller reads the car speed and deceleration (estimates, in a real car), the wheel
slip and the wheel's circumferential acceleration ω̇·re.
"""

from dataclasses import dataclass

BUILD, HOLD, DUMP, OFF = "build", "hold", "dump", "off"


@dataclass
class AbsController:
    max_pressure_bar: float = 100.0
    first_rise_bar_s: float = 1500.0
    rise_bar_s: float = 100.0
    dump_bar_s: float = 300.0
    relative_decel_threshold_m_s2: float = 15.0
    first_rise_decel_threshold_m_s2: float = 80.0
    relative_accel_threshold_m_s2: float = 4.0
    slip_min: float = 0.04
    slip_max: float = 0.35
    reapply_fraction: float = 0.8
    max_hold_s: float = 0.03
    cutoff_speed_m_s: float = 2.0

    pressure_bar: float = 0.0
    phase: str = BUILD
    dumps: int = 0
    peak_slip_estimate: float = 0.15
    held_s: float = 0.0

    def update(self, speed_m_s, car_accel_m_s2, slip, wheel_accel_m_s2, dt):
        """The pressure command for the next step."""
        if speed_m_s < self.cutoff_speed_m_s:
            self.phase = OFF
            self.pressure_bar = self.max_pressure_bar
            return self.pressure_bar
        if self.phase == OFF:
            self.phase = BUILD
        relative = wheel_accel_m_s2 - car_accel_m_s2
        # The fast first rise decelerates the wheel hard even before the peak: a wider margin.
        threshold = self.first_rise_decel_threshold_m_s2 if self.dumps == 0 else self.relative_decel_threshold_m_s2
        running_away = relative < -threshold and slip > self.slip_min
        if self.phase != DUMP and (running_away or slip > self.slip_max):
            self.phase = DUMP
            self.dumps += 1
            self.peak_slip_estimate = min(max(slip, 0.02), self.slip_max)
        elif self.phase == DUMP and relative > self.relative_accel_threshold_m_s2:
            self.phase = HOLD
        elif self.phase == HOLD and (slip < self.reapply_fraction * self.peak_slip_estimate or self.held_s > self.max_hold_s):
            self.phase = BUILD
        self.held_s = self.held_s + dt if self.phase == HOLD else 0.0
        rise = self.first_rise_bar_s if self.dumps == 0 else self.rise_bar_s
        rate = {BUILD: rise, HOLD: 0.0, DUMP: -self.dump_bar_s}[self.phase]
        self.pressure_bar = min(max(self.pressure_bar + rate * dt, 0.0), self.max_pressure_bar)
        return self.pressure_bar
