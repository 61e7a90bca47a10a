//! The payload changes of Section IV: M(x1) and V(x1, x2) multiplied by a factor inside
//! windows of time.

flexible_joint_common::codec_struct! {
    /// The payload changes of Section IV: M and V are multiplied by `factor` inside `count`
    /// windows of length `duration`, the first starting at `first_on`, one every `period`.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct PayloadSchedule {
        pub enabled: bool,
        /// Section IV: 3.
        pub factor: f64,
        /// Section IV: 5 s.
        pub first_on: f64,
        /// Section IV: 4 s (5–9, 15–19, 25–29, 35–39 s).
        pub duration: f64,
        /// Section IV: 10 s.
        pub period: f64,
        /// Section IV: 4.
        pub count: i32,
    }
}

impl PayloadSchedule {
    /// Tolerance on the window edges, so that t = 5 − 1e-15 (a time computed in floating
    /// point) counts as inside the window that starts at 5 s.
    const EDGE: f64 = 1e-9;

    /// The factor on M and V at time `t`: 1, or `factor` inside a window.
    pub fn scale(&self, t: f64) -> f64 {
        if !self.enabled || self.count <= 0 {
            return 1.0;
        }
        let since = t - self.first_on + Self::EDGE;
        if since < 0.0 {
            return 1.0;
        }
        let window = (since / self.period).floor();
        if window >= self.count as f64 {
            return 1.0;
        }
        if since - window * self.period < self.duration {
            self.factor
        } else {
            1.0
        }
    }

    /// The first edge of a window (its start or its end) after `t`, if one is left: where
    /// [`PayloadSchedule::scale`] may change (with overlapping windows some edges change
    /// nothing). An edge within the edge tolerance of `t` counts as passed.
    pub fn next_edge(&self, t: f64) -> Option<f64> {
        if !self.enabled || self.count <= 0 {
            return None;
        }
        let since = t - self.first_on + Self::EDGE;
        if since < 0.0 {
            return Some(self.first_on);
        }
        let window = if self.count > 1 && self.period > 0.0 {
            (since / self.period).floor().min(self.count as f64 - 1.0)
        } else {
            0.0
        };
        let start = self.first_on + window * self.period;
        if since - window * self.period < self.duration {
            Some(start + self.duration)
        } else if window + 1.0 < self.count as f64 {
            Some(start + self.period)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn payload_schedule_switches_where_section_iv_says() {
        let s = crate::PlantParams::paper().payload;
        let on = [5.0, 5.5, 8.999, 15.0, 18.99, 25.0, 35.0, 38.999];
        let off = [
            0.0, 4.999, 9.0, 9.5, 14.999, 19.0, 29.0, 34.99, 39.0, 45.0, 55.0,
        ];
        for t in on {
            assert_eq!(s.scale(t), 3.0, "t = {t}");
        }
        for t in off {
            assert_eq!(s.scale(t), 1.0, "t = {t}");
        }
        // A time computed in floating point just below an edge counts as the edge.
        assert_eq!(s.scale(0.1 * 50.0 - 1e-14), 3.0);
        assert_eq!(s.scale(9.0 - 1e-14), 1.0);
        assert_eq!(
            PayloadSchedule {
                enabled: false,
                ..s
            }
            .scale(6.0),
            1.0
        );
        assert_eq!(PayloadSchedule { count: 1, ..s }.scale(16.0), 1.0);
    }

    #[test]
    fn the_next_edge_is_where_the_factor_changes() {
        let s = crate::PlantParams::paper().payload;
        let edges: Vec<f64> =
            std::iter::successors(s.next_edge(0.0), |&t| s.next_edge(t)).collect();
        assert_eq!(edges, [5.0, 9.0, 15.0, 19.0, 25.0, 29.0, 35.0, 39.0]);
        // Between two edges the factor is constant; across each it changes.
        for w in edges.windows(2) {
            let inside = 0.5 * (w[0] + w[1]);
            assert_eq!(s.scale(w[0]), s.scale(inside));
            assert_ne!(s.scale(w[0] - 1e-6), s.scale(w[0]));
        }
        // A time computed just below an edge counts as the edge.
        assert_eq!(s.next_edge(5.0 - 1e-13), Some(9.0));
        assert_eq!(s.next_edge(39.0), None);
        assert_eq!(
            PayloadSchedule {
                enabled: false,
                ..s
            }
            .next_edge(0.0),
            None
        );
        let one = PayloadSchedule {
            count: 1,
            period: 0.0,
            ..s
        };
        assert_eq!(one.next_edge(6.0), Some(9.0));
        assert_eq!(one.next_edge(9.5), None);
    }
}
