//! The travel: the whole tread moved over any number of slots in one update under held
//! conditions, so that an integrated wheel's step costs what its elements need, not what the
//! slots crossed do ([`TreadState::travel`]), and the slot-by-slot sweeps it is tested against.

use super::{
    Interval, Slip, Sweep, TreadElement, TreadLaw, TreadState, TreadSummary, SHORTEST_MOVE_S,
};
use crate::physics::geometry::Contact;
use crate::physics::kinematics::Kinematics;

/// A move of the whole tread over any number of slots under held conditions: see
/// [`TreadState::travel`].
#[derive(Debug, Clone, Copy)]
pub struct Travel {
    /// How long it lasts (≥ SHORTEST_MOVE_S) [s].
    pub dt: f64,
    /// How fast the bases cross the slots (> 0) [1/s].
    pub slots_per_s: f64,
    /// Travel-frame wheel-centre speed V [m/s].
    pub speed_m_per_s: f64,
    /// Travel-frame wheel spin ω > 0 over the move, the one that gives `slots_per_s` [rad/s].
    pub omega_rad_per_s: f64,
}

impl Travel {
    /// A sweep of `dt` on to `phase_end` at this travel's speed and spin (travels run without
    /// the low-speed damping).
    fn sweep(&self, dt: f64, phase_end: f64) -> Sweep {
        Sweep {
            dt,
            phase_end,
            speed_m_per_s: self.speed_m_per_s,
            omega_rad_per_s: self.omega_rad_per_s,
            damping_s: 0.0,
        }
    }
}

/// A sliding tip's sliding speed forgets where it started within a few relaxation times
/// β·p/Kx of Eq. 19: over a long travel, a tip that slides takes its path's last this many
/// relaxation times slot by slot, and what comes before in one update (e⁻⁴, 2 % of the error
/// of that update, is left). Over the envelope grid the travel then follows the slot-by-slot
/// tread within 0.004 % of μ·Fz (tests/stepping.rs; with 2 it was 0.045 %, with 9 0.002 %).
const SLIDE_MEMORY_RELAXATIONS: f64 = 4.0;

/// What a travel takes at each node of the contact, once for all the elements that pass it.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct NodeWork {
    pressure_pa: f64,
    /// V − V1 [m/s].
    slip_m_per_s: f64,
    /// A stuck tip's travel over the slot that ends here [m].
    slot_travel_m: f64,
    /// The static limit of a stuck tip's deformation here [m].
    stick_limit_m: f64,
    /// A slot's length in Eq. 19's relaxation times at this pressure.
    slot_relaxations: f64,
    /// A sliding tip's friction bound here, its sliding speed taken as the drag [m].
    slide_bound_m: f64,
    /// The first node from here on where a tip on its slide bound may stop sliding over the slot
    /// after it (see [`TreadState::travel`]); N if none.
    slides_until: usize,
}

impl TreadState {
    /// Moves the tread `travel.dt` on under held conditions as the slot-by-slot sweeps would at a
    /// held spin, at a cost that does not grow with the slots crossed.
    ///
    /// - Elements that entered on the way all followed one path from the leading edge, a slot a
    ///   sweep: one element is marched along it, and each takes its state at its entry's node,
    ///   moved on by the last part slot.
    /// - An old element that sticks moves exactly, node by node at the cost of an addition and
    ///   the stick limit's test there (the sweeps' own arithmetic); from a breakaway it steps.
    /// - One that slides forgets where its sliding speed started within a few relaxation times
    ///   β·p/Kx of Eq. 19: it takes its path's last SLIDE_MEMORY_RELAXATIONS of them slot by slot
    ///   and what comes before in one update, where V − V1 keeps one sign over the contact and it
    ///   keeps sliding at every node on the way (elsewhere it may stick again: slot by slot).
    ///
    /// Returns the summary of where the elements end.
    pub fn travel(
        &mut self,
        contact: &Contact,
        kinematics: Kinematics,
        law: &TreadLaw,
        travel: Travel,
    ) -> TreadSummary {
        let rate = travel.slots_per_s;
        let phase_start = self.phase;
        let (whole, phase_end) = self.phase_after(travel.dt, rate);
        let speed = travel.speed_m_per_s;
        if whole < 1.0 {
            // Within the slot: one sweep is the move.
            return self.sweep(contact, kinematics, law, travel.sweep(travel.dt, phase_end));
        }
        self.refresh_nodes(contact, kinematics, law);
        let n = self.elements.len();
        // More entries than elements: the whole tread is new. Otherwise old element j ends as
        // element j + entered, along pieces 0..=last: the rest of its slot, whole slots between
        // nodes, and a part slot.
        let entered = if whole >= n as f64 { n } else { whole as usize };
        let last = entered;
        // Old element j is element j + entered from here on (the slot rule), still where it was.
        self.take_slots(entered, phase_end);
        let base_speed = kinematics.base_speed_law(contact, travel.omega_rad_per_s);
        let slot = Interval::new(1.0 / rate);
        let first_part = Interval::new((1.0 - phase_start) / rate);
        let last_part = Interval::new(phase_end / rate);
        let pressure = &contact.pressure;
        let one_sign =
            (speed - base_speed.at(0.0)) * (speed - base_speed.at(contact.half_length_m)) > 0.0;
        let slip_direction = if speed > base_speed.at(0.0) {
            1.0
        } else {
            -1.0
        };
        // β·p/Kx per Pa: Eq. 19's relaxation time at the law's largest β.
        let relaxation_s_per_pa = law.friction.decay_slope_s_per_m(0.0) * law.compliance_m3_per_n;
        let nodes = &self.nodes_m;
        for (k, work) in self.node_work.iter_mut().enumerate() {
            let pressure_pa = pressure.at(nodes[k]);
            let slip_m_per_s = speed - base_speed.at(nodes[k]);
            *work = NodeWork {
                pressure_pa,
                slip_m_per_s,
                slot_travel_m: if k > 0 {
                    speed * slot.dt - (nodes[k - 1] - nodes[k])
                } else {
                    0.0
                },
                stick_limit_m: law.stick_limit_m_per_pa * pressure_pa,
                slot_relaxations: slot.dt / (relaxation_s_per_pa * pressure_pa),
                slide_bound_m: law
                    .friction
                    .coefficient((slip_direction * slip_m_per_s).max(0.0))
                    * pressure_pa
                    * law.compliance_m3_per_n,
                slides_until: n,
            };
        }
        // A tip on its bound at node k slides on over the next slot where the ground drags it
        // and the bound there stays under the bound here plus that drag.
        let mut until = n;
        for k in (1..n).rev() {
            let (here, next) = (&self.node_work[k], &self.node_work[k + 1]);
            let drag = slip_direction * next.slot_travel_m;
            if !(drag > 0.0 && here.slide_bound_m + drag > next.slide_bound_m) {
                until = k;
            }
            self.node_work[k].slides_until = until;
        }
        let work = &self.node_work[..];
        let part_step =
            |element: &mut TreadElement, x_start: f64, x_end: f64, interval: Interval| {
                if interval.dt >= SHORTEST_MOVE_S {
                    let slip = Slip::along(speed, speed * interval.dt, &base_speed, x_start, x_end);
                    element.step(slip, interval, pressure.at(x_end), law);
                }
            };
        // Node k to node k + 1, with the sweeps' arithmetic.
        let full_slot = |element: &mut TreadElement, k: usize| {
            let slip = Slip {
                travel_m: work[k + 1].slot_travel_m,
                start_m_per_s: work[k].slip_m_per_s,
                end_m_per_s: work[k + 1].slip_m_per_s,
            };
            element.step(slip, slot, work[k + 1].pressure_pa, law);
        };
        // Entered elements: element i entered i + θ_end slots before the end.
        let mut marched = TreadElement::default();
        for i in 0..entered {
            let mut element = marched;
            part_step(
                &mut element,
                nodes[i],
                Self::position(nodes, i, phase_end),
                last_part,
            );
            element.damping_stress_pa = 0.0;
            self.elements[i] = element;
            if i + 1 < entered {
                full_slot(&mut marched, i);
            }
        }
        for j in 0..n - entered {
            let x_start = Self::position(nodes, j, phase_start);
            let x_end = Self::position(nodes, j + last, phase_end);
            let piece_step = |element: &mut TreadElement, k: usize| {
                if k == 0 {
                    part_step(element, x_start, nodes[j + 1], first_part);
                } else if k < last {
                    full_slot(element, j + k);
                } else {
                    part_step(element, nodes[j + last], x_end, last_part);
                }
            };
            // A stuck tip's travel over piece k, and its stick limit where the piece ends.
            let stuck_move = |k: usize| -> (f64, f64) {
                if k == 0 {
                    let travel = speed * first_part.dt - (x_start - nodes[j + 1]);
                    (travel, work[j + 1].pressure_pa)
                } else if k < last {
                    (work[j + k + 1].slot_travel_m, work[j + k + 1].pressure_pa)
                } else {
                    let travel = speed * last_part.dt - (nodes[j + last] - x_end);
                    (travel, pressure.at(x_end))
                }
            };
            // Pieces from..=last hold the path's last SLIDE_MEMORY_RELAXATIONS relaxation times
            // (each piece's relaxation taken at its start's pressure, the higher in the rear).
            // Taken once the tip slides (most stuck ones never do).
            let mut remembered: Option<usize> = None;
            let mut remembered_from = || {
                *remembered.get_or_insert_with(|| {
                    let mut relaxations = phase_end * work[j + last].slot_relaxations;
                    let mut k = last;
                    while k > 1 && relaxations < SLIDE_MEMORY_RELAXATIONS {
                        k -= 1;
                        relaxations += work[j + k].slot_relaxations;
                    }
                    k
                })
            };
            let mut element = self.elements[j + entered];
            let mut m = 0;
            while m <= last {
                if element.is_sliding() {
                    let remembered_from = remembered_from();
                    // Whether it slides at every node from piece m to piece `remembered_from`:
                    // the bound there (its sliding speed taken as the drag) stays under its
                    // deformation plus the ground's travel.
                    let skips = one_sign
                        && remembered_from > m + 1
                        && element.slide_direction == slip_direction
                        && {
                            // Over piece m from its own deformation, then node by node.
                            let travel = if m == 0 {
                                stuck_move(0).0
                            } else {
                                work[j + m + 1].slot_travel_m
                            };
                            let drag = slip_direction * travel;
                            drag > 0.0
                                && element.deformation_m.abs() + drag
                                    > work[j + m + 1].slide_bound_m
                                && work[j + m + 1].slides_until >= j + remembered_from
                        };
                    if skips {
                        let (from, dt) = if m == 0 {
                            let whole_slots = (remembered_from - 1) as f64 * slot.dt;
                            (x_start, first_part.dt + whole_slots)
                        } else {
                            (nodes[j + m], (remembered_from - m) as f64 * slot.dt)
                        };
                        let to = nodes[j + remembered_from];
                        part_step(&mut element, from, to, Interval::new(dt));
                        m = remembered_from;
                    } else {
                        piece_step(&mut element, m);
                        m += 1;
                    }
                    continue;
                }
                // Stuck: exact while the trial stays within the static limit at each node.
                let mut trial = element.deformation_m;
                let mut breaks = None;
                let mut k = m;
                let part = |k: usize, trial: &mut f64| {
                    let (travel, pressure_pa) = stuck_move(k);
                    let next = *trial + travel;
                    let beyond = next.abs() > law.stick_limit_m_per_pa * pressure_pa;
                    if !beyond {
                        *trial = next;
                    }
                    beyond
                };
                if k == 0 {
                    if part(0, &mut trial) {
                        breaks = Some(0);
                    }
                    k = 1;
                }
                while breaks.is_none() && k < last {
                    let node = &work[j + k + 1];
                    let next = trial + node.slot_travel_m;
                    if next.abs() > node.stick_limit_m {
                        breaks = Some(k);
                    } else {
                        trial = next;
                        k += 1;
                    }
                }
                if breaks.is_none() && part(last, &mut trial) {
                    breaks = Some(last);
                }
                element.deformation_m = trial;
                match breaks {
                    None => m = last + 1,
                    Some(k) => {
                        piece_step(&mut element, k);
                        m = k + 1;
                    }
                }
            }
            element.damping_stress_pa = 0.0;
            self.elements[j + entered] = element;
        }
        let summary = self.fresh_summary(law.stiffness_n_per_m3);
        self.summary = Some(summary);
        summary
    }

    /// The travel in sweeps of a slot at most, as the slot-limited stepping moves the tread: the
    /// reference [`TreadState::travel`] is tested against.
    #[cfg(any(test, feature = "reference-steppers"))]
    pub fn travel_slot_by_slot(
        &mut self,
        contact: &Contact,
        kinematics: Kinematics,
        law: &TreadLaw,
        travel: Travel,
    ) -> TreadSummary {
        let mut elapsed = 0.0;
        let mut summary = self.summary(law.stiffness_n_per_m3);
        while travel.dt - elapsed >= SHORTEST_MOVE_S {
            let (dt, phase_end) = self.slot_substep(travel.dt - elapsed, travel.slots_per_s);
            summary = self.sweep(contact, kinematics, law, travel.sweep(dt, phase_end));
            elapsed += dt;
        }
        summary
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::friction::FrictionParams;

    #[test]
    fn a_travel_lands_where_slot_by_slot_sweeps_do() {
        // Braked at 10 % slip at 30 m/s, then moved 1 ms (seven slots) at a spin 2 % of
        // slip faster: entries, old stuck tips that break away, and sliding ones.
        let friction = FrictionParams::default();
        let law = TreadLaw::new(3e7, &friction);
        let tire = crate::physics::geometry::TireParams::default();
        let contact = Contact::new(
            &tire,
            crate::physics::pressure::PressureShape::Parabolic,
            3000.0,
            2e5,
        )
        .unwrap();
        let kinematics = Kinematics::RigidRotation;
        let mut start = TreadState::new(40);
        let spin = |slip: f64| (1.0 - slip) * 30.0 / contact.free_rolling_radius_m;
        let spacing = start.spacing();
        let rate = |omega: f64| crate::physics::kinematics::xi_rate(&contact, omega) / spacing;
        start.march_steady(&contact, kinematics, &law, 30.0, spin(0.1), rate(spin(0.1)));
        let travel = Travel {
            dt: 1e-3,
            slots_per_s: rate(spin(0.08)),
            speed_m_per_s: 30.0,
            omega_rad_per_s: spin(0.08),
        };
        let mut fast = start.clone();
        let moved = fast.travel(&contact, kinematics, &law, travel);
        let mut slots = start.clone();
        let swept = slots.travel_slot_by_slot(&contact, kinematics, &law, travel);
        assert!(travel.dt * travel.slots_per_s > 5.0);
        assert!((fast.phase() - slots.phase()).abs() < 1e-12);
        let (fx_fast, fx_slots) = (
            moved.integrals.force_n(3000.0),
            swept.integrals.force_n(3000.0),
        );
        assert!(
            (fx_fast - fx_slots).abs() < 1e-4 * 3000.0,
            "{fx_fast} {fx_slots}"
        );
        for (a, b) in fast.elements().iter().zip(slots.elements()) {
            assert_eq!(a.slide_direction, b.slide_direction);
            assert!(
                (a.deformation_m - b.deformation_m).abs() < 1e-7,
                "{a:?} {b:?}"
            );
        }
        // What it returns is its summary, as a fresh pass takes it.
        assert_eq!(moved, fast.fresh_summary(law.stiffness_n_per_m3));
    }
}
