// The scratch pool against what the passes rely on: an array given back is
// lent again (the same storage) to a borrower of its size or less, so a step
// allocates nothing once the first one has run; two arrays held at once never
// share storage; a value-filled array holds the value; releasing the pool
// leaves it holding nothing, and the arrays borrowed then stay valid.
#include <Teuchos_UnitTestHarness.hpp>

#include "core/ScratchArray.hpp"

namespace {
using namespace nami;

TEUCHOS_UNIT_TEST(ScratchArray, StorageIsLentAgain)
{
  releaseScratchPool();
  const double* first = nullptr;
  {
    ScratchArray a(1000, 1.5);
    first = a.data();
    TEST_EQUALITY(a.size(), std::size_t{1000});
    int wrong = 0;
    for (std::size_t k = 0; k < a.size(); ++k) wrong += a[k] != 1.5;
    TEST_EQUALITY_CONST(wrong, 0);
  }
  TEST_ASSERT(scratchPoolBytes() >= 1000 * sizeof(double));
  {
    ScratchArray b(900, 0.0);  // smaller: the same storage
    TEST_EQUALITY(b.data(), first);
    TEST_EQUALITY(b[899], 0.0);
    TEST_EQUALITY(scratchPoolBytes(), std::size_t{0});  // lent out
    ScratchArray c(900);                                // held at once: its own storage
    TEST_INEQUALITY(c.data(), first);
  }
  {
    ScratchArray d(1000 + 1000 / 16);  // the room kept beyond the first size: still the first storage
    TEST_EQUALITY(d.data(), first);
    ScratchArray e(5000);  // larger than any kept: the other kept one is made larger
    TEST_EQUALITY(scratchPoolBytes(), std::size_t{0});
  }
}

TEUCHOS_UNIT_TEST(ScratchArray, ReleaseFreesThePool)
{
  releaseScratchPool();
  ScratchArray held(500, 2.0);
  {
    ScratchArray given(700);
  }
  TEST_ASSERT(scratchPoolBytes() >= 700 * sizeof(double));
  releaseScratchPool();
  TEST_EQUALITY(scratchPoolBytes(), std::size_t{0});
  TEST_EQUALITY(held[499], 2.0);  // a borrowed array is its holder's
  ScratchArray moved(std::move(held));
  TEST_EQUALITY(moved.size(), std::size_t{500});
  TEST_EQUALITY(moved[0], 2.0);
}

}  // namespace
