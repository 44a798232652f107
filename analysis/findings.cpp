#include "analysis/findings.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis/files.h"

namespace opensim::analysis {
namespace {

// Closed forms of the undamped limits (zeta = 0), from each stability polynomial.
std::string closedForm(sim::Integrator m) {
  switch (m) {
    case sim::Integrator::Euler:
      return "0: |1 + iy| > 1";
    case sim::Integrator::Heun:
    case sim::Integrator::Midpoint:
      return "0: |R(iy)|^2 = 1 + y^4/4";
    case sim::Integrator::RK4:
      return "2 sqrt 2 = 2.828: |R(iy)|^2 = 1 - y^6/72 + y^8/576";
    case sim::Integrator::SymplecticEuler:
    case sim::Integrator::VelocityVerlet:
      return "2: trace 2 - y^2, det 1";
    case sim::Integrator::Dopri5:
      return "root of |R(iy)| = 1, R = e^z to z^5 + z^6/600";
    case sim::Integrator::ImplicitEuler:
      return "none: |1/(1 - iy)| < 1";
  }
  return "";
}

std::string limitText(double limit) {
  if (limit == 0.0) return "unstable";
  if (limit >= 10.0) return ">= 10";
  return number(limit, "%.4f");
}

std::string firstSentence(const std::string& note) {
  const size_t cut = std::min(note.find(';'), size_t(110));
  return cut < note.size() ? note.substr(0, cut) + "..." : note;
}

}  // namespace

std::string findingsMarkdown(const Report& r) {
  std::ostringstream md;
  md << "## Findings\n\n";
  int within = 0, total = 0;
  std::ostringstream off;
  for (const OrderRow& o : r.orders) {
    if (!o.observed) continue;
    ++total;
    if (std::abs(o.observed->order - o.theory) <= 0.15) {
      ++within;
    } else {
      off << (off.tellp() > 0 ? ", " : "") << o.label << " on " << o.caseName << " "
          << number(o.observed->order, "%.2f") << " (theory " << o.theory << ")";
    }
  }
  md << "- **Orders.** " << within << " of " << total
     << " measured series are within 0.15 of their theoretical order.";
  if (off.tellp() > 0) md << " The others: " << off.str() << ".";
  md << "\n";

  const auto orderOf = [&](const std::string& caseName, const std::string& label) {
    for (const OrderRow& o : r.orders)
      if (o.caseName == caseName && o.label == label && o.observed) return o.observed->order;
    return 0.0;
  };
  std::string superconvergent;
  for (const char* c : {"kepler-e0.9", "rutherford"})
    if (orderOf(c, "symplectic-euler") > 1.5) superconvergent += std::string(" ") + c;
  if (!superconvergent.empty())
    md << "  Symplectic Euler measures order 2 on" << superconvergent
       << ": it is velocity Verlet conjugated by a half kick (v += h a / 2), an O(h) change of "
          "the velocity alone, which vanishes far from the nucleus (the Rutherford angle is read "
          "there) and, at the Kepler pericentre, is perpendicular to the velocity, changing "
          "neither energy nor period; so only Verlet's O(h^2) is left in those errors. With "
          "damping (the springs, the rope) it is order 1.\n";
  md << "  The adaptive dopri5's slopes against work exceed 5 at loose tolerances, where a "
        "floor of steps (starting-step selection, the few steps any run needs) dominates the "
        "cost; on the stiff scenes its cost is set by stability, not by the tolerance, and "
        "no slope is read.\n";

  const DriftRow* longest = nullptr;
  for (const DriftRow& d : r.drift)
    if (!longest || d.orbits > longest->orbits) longest = &d;
  if (longest) {
    md << "- **Kepler drift** (e = 0.9, " << longest->orbits
       << " orbits; energy error over the last tenth of the orbits against the first tenth):";
    std::string bounded, growing, lost;
    for (const DriftRow& d : r.drift) {
      if (d.orbits != longest->orbits) continue;
      const std::string item = " " + d.setting.label() + " (" +
                               number(d.energyLastWindow / d.energyFirstWindow, "%.2g") + "x)";
      if (!d.stable || d.energyDrift >= 0.5)
        lost += " " + d.setting.label();
      else if (d.energyLastWindow <= 1.5 * d.energyFirstWindow)
        bounded += item;
      else
        growing += item;
    }
    md << " bounded:" << (bounded.empty() ? " none" : bounded)
       << "; growing:" << (growing.empty() ? " none" : growing)
       << "; orbit lost (energy error over 50%) at this step:" << (lost.empty() ? " none" : lost)
       << ".\n";
  }

  double worst = 0.0;
  for (const StabilityRow& s : r.stability)
    if (s.method != sim::Integrator::ImplicitEuler)
      worst = std::max(worst, std::abs(s.measured - s.theory));
  md << "- **Stability.** The measured limits of omega h match the stability polynomials "
     << (worst < 1e-9 ? std::string("to the bisection's resolution (1e-12 relative)")
                      : "within " + number(worst, "%.1e"))
     << " (table below): Euler, Heun and midpoint grow on the undamped spring at any step, "
        "RK4 holds to 2 sqrt 2, symplectic Euler and velocity Verlet to 2, the fixed-step "
        "dopri5 only to about 1 (its stability polynomial leaves the imaginary axis early); "
        "implicit Euler has no limit.\n";

  md << "- **Stiff springs at the frame step (1/30 s).**";
  for (const char* scene : {"rope ks 20000", "cloth ks 20000"}) {
    int explicitRuns = 0, failed = 0;
    double implicitStrain = -1;
    for (const FrameStepRow& f : r.frameStep) {
      if (f.scene != scene) continue;
      if (f.setting.method == sim::Integrator::ImplicitEuler) {
        implicitStrain = f.finite ? f.maxStrain : -1;
      } else if (!f.setting.adaptive()) {
        ++explicitRuns;
        failed += !f.finite || f.maxStrain > 0.02;
      }
    }
    md << " " << scene << ": " << failed << " of " << explicitRuns
       << " fixed-step explicit runs blew up or stretched over 2%; implicit Euler "
       << (implicitStrain >= 0
               ? "stayed finite with max strain " + number(100 * implicitStrain, "%.2g") + "%"
               : std::string("failed"))
       << ".";
  }
  md << "\n";

  int flips = 0, shots = 0;
  for (const TunnellingRow& t : r.tunnelling) {
    flips += t.result.signFlips;
    shots += t.result.shots;
  }
  md << "- **Tunnelling.** " << flips << " sign flips in " << shots
     << " shots (every integrator, triangle and plane, steps 10 to 1000 times the distance).\n";
  return md.str();
}

std::string detailsMarkdown(const Report& r) {
  std::ostringstream md;
  md << "## Kepler orbit, e = 0.9: drift over many orbits\n\nMax relative error of the energy "
        "and the angular momentum, sampled after every step; fixed steps of T/2000, dopri5 at "
        "tolerance 1e-8 in frames of T/100.\n\n"
     << "| method | orbits | energy | angular momentum | energy, first tenth | energy, last "
        "tenth | last / first | evaluations | seconds |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const DriftRow& d : r.drift) {
    md << "| " << d.setting.label() << " | " << d.orbits << " | ";
    if (!d.stable) {
      md << "failed: " << firstSentence(d.note) << " | | | | | | |\n";
      continue;
    }
    md << number(d.energyDrift, "%.2e") << " | " << number(d.momentumDrift, "%.2e") << " | "
       << number(d.energyFirstWindow, "%.2e") << " | " << number(d.energyLastWindow, "%.2e")
       << " | " << number(d.energyLastWindow / d.energyFirstWindow, "%.3g") << " | "
       << d.evaluations << " | " << number(d.seconds, "%.2f") << " |\n";
  }

  md << "\n## Stability limits on the spring\n\nLargest omega h whose one-step map has "
        "spectral radius <= 1 on the whole range from 0.01: measured from each integrator's "
        "step on the spring scene, and from theory (its stability polynomial, or the "
        "hand-derived step matrix of symplectic Euler and velocity Verlet); zeta is the "
        "damping ratio. \"unstable\": grows for every step.\n\n"
     << "| method | zeta 0, theory | zeta 0, measured | zeta 0.1, theory | zeta 0.1, measured "
        "| closed form (zeta 0) |\n|---|---|---|---|---|---|\n";
  for (sim::Integrator m : sim::allIntegrators()) {
    md << "| " << sim::name(m) << (m == sim::Integrator::Dopri5 ? " (fixed step)" : "") << " |";
    for (double zeta : {0.0, 0.1}) {
      for (const StabilityRow& s : r.stability)
        if (s.method == m && s.zeta == zeta)
          md << ' ' << limitText(s.theory) << " | " << limitText(s.measured) << " |";
    }
    md << ' ' << closedForm(m) << " |\n";
  }

  md << "\n## Stiff scenes at the frame step\n\nEvery method at h = 1/30 s (dopri5 also "
        "adaptive at tolerance 1e-4 inside each frame), max strain |l - r| / r over the "
        "run.\n\n| scene | method | finite | max strain | evaluations | ms | note |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const FrameStepRow& f : r.frameStep) {
    md << "| " << f.scene << " | " << f.setting.label()
       << (f.setting.adaptive() ? " tol " + number(f.setting.tolerance, "%.0e") : "") << " | "
       << (f.finite ? "yes" : "no") << " | " << number(f.maxStrain, "%.3g") << " | "
       << f.evaluations << " | " << number(1e3 * f.seconds, "%.3g") << " | "
       << firstSentence(f.note) << " |\n";
  }

  md << "\n## Tunnelling\n\nSign flips of the signed distance (a step that crossed the "
        "target and ended behind it) over seeded random shots.\n\n"
     << "| method |";
  for (Target target : kAllTargets) md << " " << targetName(target) << ": flips / shots |";
  md << " collisions |\n|---|";
  for ([[maybe_unused]] Target target : kAllTargets) md << "---|";
  md << "---|\n";
  for (sim::Integrator m : sim::allIntegrators()) {
    md << "| " << sim::name(m) << " |";
    int responses = 0;
    for (Target target : kAllTargets) {
      std::string cell;
      for (const TunnellingRow& t : r.tunnelling) {
        if (t.label != sim::name(m) || t.target != target) continue;
        cell = std::to_string(t.result.signFlips) + " / " + std::to_string(t.result.shots);
        responses += t.result.responses;
      }
      md << " " << cell << " |";
    }
    md << " " << responses << " |\n";
  }
  return md.str();
}

}  // namespace opensim::analysis
