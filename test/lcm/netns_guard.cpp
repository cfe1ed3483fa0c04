#include "netns_guard.h"

#include <net/if.h>

#include <cstdlib>

namespace hfr::test {

bool insidePrivateNetns(std::string& why)
{
  const char* flag = std::getenv("HFR_NETNS");
  if (!flag || std::string(flag) != "1")
  {
    why = "HFR_NETNS is not 1: run through scripts/netns";
    return false;
  }
  if (lcmUrl().find("ttl=0") == std::string::npos)
  {
    why = "HFR_LCM_URL '" + lcmUrl() + "' has no ttl=0";
    return false;
  }
  // if_nameindex asks the kernel about this process's namespace (sysfs may
  // still show the namespace it was mounted in).
  struct if_nameindex* names = if_nameindex();
  if (!names)
  {
    why = "if_nameindex failed";
    return false;
  }
  bool only_lo = true;
  for (struct if_nameindex* i = names; i->if_index != 0; ++i)
  {
    if (std::string(i->if_name) != "lo")
    {
      why = std::string("network interface '") + i->if_name + "' is visible";
      only_lo = false;
    }
  }
  if_freenameindex(names);
  return only_lo;
}

std::string lcmUrl()
{
  const char* url = std::getenv("HFR_LCM_URL");
  return url ? url : "";
}

}  // namespace hfr::test
