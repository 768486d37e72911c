#pragma once
// Closed-form steady laminar flows the flow scenes are checked against, in SI (G: pressure
// gradient, Pa/m; mu: dynamic viscosity, Pa s), and the sphere array's drag normalization.
namespace qs::coupling {

// Plane Poiseuille flow between walls w apart: u(x) = G x (w - x) / (2 mu), Q = G w^3 / (12 mu)
// per unit depth.
double channel_velocity(double G, double mu, double w, double x);
double channel_flow_rate(double G, double mu, double w);

// Square duct of side s, a = s/2 (the classical series, e.g. White, Viscous Fluid Flow, 3-48):
// Q = (4 G a^4 / 3 mu) [1 - (192 / pi^5) sum_{n odd} tanh(n pi / 2) / n^5], and the velocity on
// the mid-line y = s/2 at x in [0, s].
double duct_flow_rate(double G, double mu, double s);
double duct_midline_velocity(double G, double mu, double s, double x);

// Hagen-Poiseuille: Q = pi G R^4 / (8 mu).
double pipe_flow_rate(double G, double mu, double R);

// Zick & Homsy's normalization of the drag on a sphere of a periodic array: K = F / (6 pi mu a U),
// F the whole force per sphere, U the superficial velocity.
double drag_coefficient_K(double force_per_sphere, double mu, double radius, double superficial_velocity);

}  // namespace qs::coupling
