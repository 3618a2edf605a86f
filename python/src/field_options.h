// The random-field generator's options, named as the stress runner's options
// hold them, so that generate() and stress() use exactly the type the runner
// takes; generateField() is then found by argument-dependent lookup in the
// generator's own namespace.
#pragma once

#include "stplan/stress/options.h"

namespace stplan::python {

using FieldOptions = decltype(stress::StressOptions::field);

}  // namespace stplan::python
