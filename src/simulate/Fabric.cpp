#include "simulate/Fabric.h"

#include "mesh/Errors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace plush {
namespace {

// A fabric from its stretch (a share) under the reference tension.
Fabric fromStretch(const std::string& name, double along, double across, double bias, double bendingNm) {
  return {name, kReferenceTensionNPerM / along, kReferenceTensionNPerM / across, kReferenceTensionNPerM / bias,
          bendingNm};
}

}  // namespace

double shearModulus(const Fabric& f) {
  const double stiffest = 0.5 * std::sqrt(f.alongNPerM * f.acrossNPerM);
  const double compliance = 4.0 / f.biasNPerM - 1.0 / f.alongNPerM - 1.0 / f.acrossNPerM;
  return compliance > 0 ? std::min(1.0 / compliance, stiffest) : stiffest;
}

const std::vector<std::string>& fabricNames() {
  static const std::vector<std::string> names{"cotton", "fleece", "minky"};
  return names;
}

Fabric fabricByName(const std::string& name) {
  // Stretch under the reference tension: along, across, bias; bending
  // rigidity from the range of fabric bending tests (thin woven cotton the
  // stiffest per thickness, the knits softer but thicker).
  if (name == "cotton") return fromStretch(name, 0.02, 0.03, 0.06, 1e-5);
  if (name == "fleece") return fromStretch(name, 0.04, 0.10, 0.08, 2e-5);
  if (name == "minky") return fromStretch(name, 0.03, 0.12, 0.08, 1.5e-5);
  throw InvalidInput("unknown fabric \"" + name + "\" (known: cotton, fleece, minky)");
}

Fabric inextensibleFabric(double modulusNPerM, double bendingNm) {
  return {"inextensible", modulusNPerM, modulusNPerM, modulusNPerM, bendingNm};
}

double stuffingPressurePa(const std::string& stuffing) {
  // Firm: the reference tension in a 50 mm body (p = 2 T / r); soft: less
  // than half of it, a toy that gives under a finger.
  if (stuffing == "firm") return 2000.0;
  if (stuffing == "soft") return 800.0;
  double p = 0;
  std::size_t used = 0;
  try {
    p = std::stod(stuffing, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != stuffing.size() || !std::isfinite(p))
    throw InvalidInput("stuffing \"" + stuffing + "\" is neither soft, firm nor a pressure in Pa");
  if (p <= 0) throw InvalidInput("stuffing pressure " + stuffing + " Pa is not positive");
  return p;
}

}  // namespace plush
