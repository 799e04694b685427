#include "ipopt_application.hpp"

namespace mintime::detail {

Ipopt::SmartPtr<Ipopt::IpoptApplication> new_ipopt_application() {
  // An application made the ordinary way registers every option; later ones reuse its registry.
  thread_local const Ipopt::SmartPtr<Ipopt::RegisteredOptions> registry =
      Ipopt::SmartPtr<Ipopt::IpoptApplication>(new Ipopt::IpoptApplication(false))->RegOptions();
  Ipopt::SmartPtr<Ipopt::Journalist> journalist = new Ipopt::Journalist();
  // Named "console", the journal takes print_level as Ipopt's own console would.
  journalist->AddFileJournal("console", "stderr", Ipopt::J_ITERSUMMARY);
  Ipopt::SmartPtr<Ipopt::OptionsList> options = new Ipopt::OptionsList(registry, journalist);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(registry, options, journalist);
  app->RethrowNonIpoptException(false);
  return app;
}

}  // namespace mintime::detail
