// Fabrics and stuffing for the simulation of the sewn toy (issue 38).
//
// A fabric is described by how much it stretches under a reference tension:
// along the grain, across it, and on the bias (45 degrees), plus a bending
// rigidity. These are assumptions, not measurements: plush makers' guides
// give cotton 2-3 % of stretch, fleece and minky about 4 % along and 10 %
// or more across; the bias of a woven fabric stretches most. A stuffed toy's
// fabric carries a tension of about p r / 2 (a sphere of radius r at
// pressure p): 2 kPa in a 50 mm body is 50 N/m, the reference tension here.
// The effective stretch moduli are that tension over those strains. The
// figures and their sources are in docs/simulation.md.
//
// Units: moduli in N/m (force per unit width of cloth), bending rigidity in
// N m, pressure in Pa. The solver works in mm and N internally.
#pragma once

#include <string>
#include <vector>

namespace plush {

struct Fabric {
  std::string name;
  // Effective stretch moduli of the membrane, N/m: tension per unit width
  // over the strain it gives, along the grain, across it, and along the bias
  // (45 degrees). Larger is stiffer.
  double alongNPerM = 0.0, acrossNPerM = 0.0, biasNPerM = 0.0;
  double bendingNm = 0.0;  // bending rigidity, N m (N m^2 per m of width)
};

/// The shear modulus (N/m) of the orthotropic membrane whose uniaxial
/// modulus at 45 degrees is fabric.biasNPerM (with no Poisson coupling):
/// 1/Y45 = (1/Ya + 1/Yc + 1/G) / 4. Clamped to sqrt(Ya Yc) / 2, the stiffest
/// shear for which tension stays tension in every direction (the stress of
/// a stretch is positive semidefinite), which keeps the tension-field
/// relaxation of simulate/Membrane.h sound.
double shearModulus(const Fabric& fabric);

/// The reference tension the figures below are derived at, N/m.
constexpr double kReferenceTensionNPerM = 50.0;

/// cotton (woven quilting cotton), fleece (polar fleece, a knit), minky
/// (a short-pile knit). Throws InvalidInput naming the known fabrics for
/// any other name.
Fabric fabricByName(const std::string& name);
const std::vector<std::string>& fabricNames();

/// A fabric that hardly stretches (Mylar, for the balloon's known answer):
/// `modulusNPerM` in every direction, bias included.
Fabric inextensibleFabric(double modulusNPerM, double bendingNm);

/// Stuffing pressure presets, Pa: "soft" and "firm", or a number of Pa.
/// Throws InvalidInput for anything else or a pressure that is not positive.
double stuffingPressurePa(const std::string& stuffing);

}  // namespace plush
