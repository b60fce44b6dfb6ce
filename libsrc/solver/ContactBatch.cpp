// A batch of touching pairs in structure-of-arrays form, evaluated with SIMD lanes.
// Compiled with -fno-math-errno and -fno-trapping-math (libsrc/solver/CMakeLists.txt) so that
// sqrt vectorises and the lanes' selects are if-converted without AVX-512 masks.
#include "solver/ContactBatch.hpp"

#include <tuple>
#include <variant>

#include "contact/ContactModelRegistry.hpp"
#include "solver/ContactBatchImpl.hpp"

namespace pendular::solver {

namespace contactBatchDetail {
/// The kernels the batch runs, one per law of the variant: the explicit instantiation of this
/// class instantiates evaluate() for each.
template <class Model>
struct KernelsOf;
template <class... Laws>
struct KernelsOf<std::variant<Laws...>> {
    static constexpr std::tuple evaluators{&ContactBatch::evaluate<typename Laws::Kernel>...};
};
}  // namespace contactBatchDetail

template struct contactBatchDetail::KernelsOf<contact::ContactModel>;

}  // namespace pendular::solver
