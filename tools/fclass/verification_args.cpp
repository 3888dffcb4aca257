#include "tools/fclass/verification_args.h"

namespace fclass::cli {

void VerificationArgs::addTo(CLI::App& cmd) {
  cmd.add_option("--classes", classes_dir, "folder of class files (default: bundled)");
  cmd.add_option("--patterns", patterns_dir, "folder of design-pattern files (default: bundled)");
  cmd.add_option("--only", only, "verify only these classes")->delimiter(',');
  cmd.add_option("--order", order, "how the search orders functional parts")
      ->check(CLI::IsMember({"probabilistic", "arbitrary"}));
  cmd.add_flag("--no-whole-object-test", no_whole_object_test,
               "skip the whole-object tests at the leaves");
}

ModelLibrary VerificationArgs::loadLibrary() const {
  return loadRunnableLibrary(classes_dir, patterns_dir, only);
}

void VerificationArgs::applyTo(PipelineOptions& options) const {
  options.search.ordering =
      order == "arbitrary" ? PartOrdering::kArbitrary : PartOrdering::kProbabilistic;
  options.search.whole_object_tests = !no_whole_object_test;
  options.only = only;
}

}  // namespace fclass::cli
