// The final gather of a two-level solve on a target (protocol/gather.h): after its solve is done,
// the element rows go over the link and the elements' radiosities come back. Whole rows are packed
// as many to a frame as the payload budget and the target's GATHERED buffer allow, each dense or in
// zero runs, whichever is smaller; a row larger than a frame goes in pieces. The target keeps
// nothing per element, so a frame given up for a smaller one (PayloadShrunk) is simply rebuilt.
#pragma once

#include "fixed/element_gather.h"
#include "target/target_link.h"

namespace radbake {

// The target must hold the solve these rows were made for (done, the same solved patches).
// Throws TargetError (the target refused), LinkError (a malformed answer) or what the link throws.
GatherResult gather_on_target(TargetLink& link, const QuantisedRows& rows);

}  // namespace radbake
