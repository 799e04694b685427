#pragma once
// A VerifyOutcome as the law's host process sends it to its parent (verify_run.cpp): the reports
// the host made, with every figure exact (check_text.hpp's exact_json), read back into the types
// the parent writes its files and JSON from. Private to verify/.

#include <string>

#include "mintime/verify_request.hpp"

namespace mintime::detail {

/// The outcome as the host writes it.
std::string encode_verify_outcome(const VerifyOutcome& outcome);

/// The outcome encode_verify_outcome wrote, for `request` (whose options the reports carry);
/// NumericalFailure for any other text (a host that wrote something else is not to be trusted).
VerifyOutcome decode_verify_outcome(const std::string& text, const VerifyRequest& request);

}  // namespace mintime::detail
