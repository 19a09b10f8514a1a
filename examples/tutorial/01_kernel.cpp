// 1. A smoothing kernel.
//
// Every SPH sum in turgor goes through a kernel W(r, h). This example evaluates the quartic
// kernel the paper uses and checks the property every kernel must have: it integrates to one
// over the plane. The sum below is a midpoint rule on a polar grid out to the support radius.
#include <cmath>
#include <iostream>

#include <turgor/kernels/quartic.hpp>

int main() {
  const turgor::QuarticKernel kernel;
  const double h = 6.2e-6;  // m: about 1.3 particle spacings of a 96-particle apple cell
  const double rc = turgor::QuarticKernel::support_radius * h;

  const int n = 2000;
  double integral = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * rc / n;
    integral += kernel.value(r, h) * 2.0 * turgor::pi * r * (rc / n);  // ring of radius r
  }
  std::cout << "support radius " << rc * 1e6 << " um, integral of W over the plane = " << integral << '\n';

  // dW/dr is what the pair forces use: negative inside the support, zero beyond it.
  for (double q : {0.25, 0.5, 1.0, 1.5, 2.0, 2.5})
    std::cout << "q = " << q << ": W = " << kernel.value(q * h, h) << " 1/m^2, dW/dr = " << kernel.derivative(q * h, h)
              << " 1/m^3\n";
  return std::abs(integral - 1.0) < 1e-4 ? 0 : 1;
}
