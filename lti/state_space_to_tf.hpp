#pragma once
// The transfer function of a SISO state space, C (sI - A)^-1 B + D, exactly in the coefficients:
// the Faddeev-LeVerrier recursion (Gantmacher, The Theory of Matrices, ch. IV.4) gives
//   det(sI - A) = s^n + c_{n-1} s^{n-1} + ... + c_0  and  adj(sI - A) = sum_{k=1..n} M_k s^{n-k},
//   M_1 = I,  c_{n-k} = -tr(A M_k) / k,  M_{k+1} = A M_k + c_{n-k} I,
// so num = C adj(sI - A) B + D det(sI - A). Meant for the small models users type into a config
// (a handful of states); no pole-zero cancellation is attempted.

#include "lti/state_space.hpp"
#include "lti/transfer_function.hpp"

namespace vmc {

/// Throws std::invalid_argument unless sys has one input and one output.
TransferFunction transferFunctionOf(const StateSpace& sys);

}  // namespace vmc
