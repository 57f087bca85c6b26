"""Eight quarter cars as an FMI 3.0 Co-Simulation FMU (pythonfmu3): a vehicle written outside railfmu,
coupled with RailTrack from its interface contract alone (documentation/INTERFACE.md of RailTrack).

Each wheel slot 1L..4R is a sprung mass on a spring-damper over an unsprung mass (down positive):
    m_u z_u'' = m_u g + k (z_s - z_u) + c (z_s' - z_u') - P
    m_s z_s'' = m_s g - k (z_s - z_u) - c (z_s' - z_u')
The contact point is the unsprung mass (this vehicle has no flat model: RailTrack applies the flat).
Outputs per the contract: x, z, zdot, the free contact-point acceleration (P = 0) and the mobility
1/m_u. Parameters z0 / zdot0 are the rest state RailTrack outputs as rest_z / rest_zdot."""
from pythonfmu3 import Fmi3Causality, Fmi3Slave, Fmi3Variability, Float64

WHEELS = ["1L", "1R", "2L", "2R", "3L", "3R", "4L", "4R"]
G = 9.80665


class QuarterCars(Fmi3Slave):
    author = "railfmu example"
    description = "Eight quarter cars (a third-party vehicle for RailTrack)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.time = 0.0
        self.speed_m_s = 100 / 3.6
        self.sprung_mass_kg = 9800.0
        self.unsprung_mass_kg = 703.0
        self.stiffness_n_m = 1.2e6
        self.damping_n_s_m = 1.0e4
        self.internal_step_s = 1e-5
        self.register_variable(Float64("time", causality=Fmi3Causality.independent, variability=Fmi3Variability.continuous))
        for name in ["speed_m_s", "sprung_mass_kg", "unsprung_mass_kg", "stiffness_n_m", "damping_n_s_m", "internal_step_s"]:
            self.register_variable(Float64(name, causality=Fmi3Causality.parameter, variability=Fmi3Variability.fixed))
        x0 = [36.43, 36.43, 33.93, 33.93, 26.07, 26.07, 23.57, 23.57]
        for i, w in enumerate(WHEELS):
            setattr(self, f"x0_{w}_m", x0[i])
            setattr(self, f"z0_{w}_m", 0.0)
            setattr(self, f"zdot0_{w}_m_s", 0.0)
            setattr(self, f"contact_force_{w}_n", (self.sprung_mass_kg + self.unsprung_mass_kg) * G)
            for out in ["x", "z", "zdot", "a_free", "mobility"]:
                setattr(self, f"{out}_{w}", 0.0)
            for p in [f"x0_{w}_m", f"z0_{w}_m", f"zdot0_{w}_m_s"]:
                self.register_variable(Float64(p, causality=Fmi3Causality.parameter, variability=Fmi3Variability.fixed))
            self.register_variable(Float64(f"contact_force_{w}_n", causality=Fmi3Causality.input))
        for w in WHEELS:
            for out, unit in [("x", "m"), ("z", "m"), ("zdot", "m_s"), ("a_free", "m_s2"), ("mobility", "1_kg")]:
                setattr(self, f"{out}_{w}_{unit}", 0.0)
                self.register_variable(Float64(f"{out}_{w}_{unit}", causality=Fmi3Causality.output))
        self.state = None

    def _rest(self):
        """Rest state: the unsprung mass at the rail's rest z, the spring carrying the sprung mass."""
        s = []
        for w in WHEELS:
            zu, vu = getattr(self, f"z0_{w}_m"), getattr(self, f"zdot0_{w}_m_s")
            s.append([zu, vu, zu + self.sprung_mass_kg * G / self.stiffness_n_m, vu])
        return s

    def _free_acc(self, zu, vu, zs, vs):
        return G + (self.stiffness_n_m * (zs - zu) + self.damping_n_s_m * (vs - vu)) / self.unsprung_mass_kg

    def _outputs(self):
        state = self.state if self.state is not None else self._rest()
        for i, w in enumerate(WHEELS):
            zu, vu, zs, vs = state[i]
            setattr(self, f"x_{w}_m", getattr(self, f"x0_{w}_m") + self.speed_m_s * self.time)
            setattr(self, f"z_{w}_m", zu)
            setattr(self, f"zdot_{w}_m_s", vu)
            setattr(self, f"a_free_{w}_m_s2", self._free_acc(zu, vu, zs, vs))
            setattr(self, f"mobility_{w}_1_kg", 1.0 / self.unsprung_mass_kg)

    def enter_initialization_mode(self):
        self._outputs()

    def exit_initialization_mode(self):
        self.state = self._rest()
        self._outputs()

    def _rhs(self, s, p):
        zu, vu, zs, vs = s
        f = self.stiffness_n_m * (zs - zu) + self.damping_n_s_m * (vs - vu)
        return [vu, G + (f - p) / self.unsprung_mass_kg, vs, G - f / self.sprung_mass_kg]

    def do_step(self, current_time, step_size):
        n = max(1, int(-(-step_size // self.internal_step_s)))
        dt = step_size / n
        for i, w in enumerate(WHEELS):
            p = getattr(self, f"contact_force_{w}_n")
            s = self.state[i]
            for _ in range(n):
                k1 = self._rhs(s, p)
                k2 = self._rhs([a + 0.5 * dt * b for a, b in zip(s, k1)], p)
                k3 = self._rhs([a + 0.5 * dt * b for a, b in zip(s, k2)], p)
                k4 = self._rhs([a + dt * b for a, b in zip(s, k3)], p)
                s = [a + dt / 6 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(s, k1, k2, k3, k4)]
            self.state[i] = s
        self.time = current_time + step_size
        self._outputs()
        return True
