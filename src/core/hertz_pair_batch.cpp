// The batched pair loop under contact.model: hertz (HertzNormal, contact_law.hpp), in a
// translation unit of its own so that the force loops' units hold the linear law's batch
// instances only and inline them as they would without the Hertz law.
#include "core/pair_kernel.hpp"

namespace crater {

template <bool kFriction>
std::int64_t evaluateHertzPairBatch(const BodyArrays& p, const PairArrays& q, std::size_t begin,
                                    std::size_t count, const ContactLaw& law, double dt, PairBatch& out) {
  return evaluatePairBatchWith<WideBackend, kFriction, HertzNormal>(p, q, begin, count, law, dt, out);
}

template std::int64_t evaluateHertzPairBatch<true>(const BodyArrays&, const PairArrays&, std::size_t, std::size_t,
                                                   const ContactLaw&, double, PairBatch&);
template std::int64_t evaluateHertzPairBatch<false>(const BodyArrays&, const PairArrays&, std::size_t,
                                                    std::size_t, const ContactLaw&, double, PairBatch&);

}  // namespace crater
