#include <siftvs/control/LoopOutcome.h>

namespace siftvs::control
{

// from the name table
std::string toString(StopReason reason) { return nameOf(reason); }

} // namespace siftvs::control
