/// @file netns_guard.h
/// Tests that send LCM refuse to run unless they are inside scripts/netns:
/// a private network namespace with only loopback and a ttl=0 LCM URL.
#pragma once

#include <string>

namespace hfr::test {

/// True when this process sees only the loopback interface, HFR_NETNS=1 and
/// HFR_LCM_URL has ttl=0; otherwise false with the reason in @p why.
bool insidePrivateNetns(std::string& why);

/// HFR_LCM_URL (only meaningful when insidePrivateNetns()).
std::string lcmUrl();

}  // namespace hfr::test
