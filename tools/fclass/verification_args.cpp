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
  cmd.add_flag("--interleave", interleave,
               "verify the classes together, the next step to the class of highest P+; stop "
               "those that cannot outrank an accepted class (same classification)");
  cmd.add_flag("--index", class_index,
               "skip the classes a cheap pass over the primitive parts finds impossible "
               "(same verdicts)");
}

ModelLibrary VerificationArgs::loadLibrary() const {
  return loadRunnableLibrary(classes_dir, patterns_dir, only);
}

void VerificationArgs::applyTo(PipelineOptions& options) const {
  options.search.ordering =
      order == "arbitrary" ? PartOrdering::kArbitrary : PartOrdering::kProbabilistic;
  options.search.whole_object_tests = !no_whole_object_test;
  options.search.interleave = interleave;
  options.search.class_index = class_index;
  options.only = only;
}

}  // namespace fclass::cli
