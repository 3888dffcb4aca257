#include "engine/search/class_verifier.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include "engine/recognizers/cue_ids.h"
#include "engine/relations/relation.h"
#include "engine/search/knowledge_repository.h"
#include "engine/search/probability.h"
#include "engine/search/utility.h"

namespace fclass {

namespace {

std::string fmt3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string relationLabel(const RelationModel& r) {
  std::string out = r.relation + "(";
  for (size_t i = 0; i < r.parts.size(); ++i) out += (i ? ", " : "") + r.parts[i];
  return out + ")";
}

/// One way to extend the mapping by one part.
struct Candidate {
  const Hypothesis* hypothesis = nullptr;  ///< nullptr: optional part left out
  Likelihoods likelihoods;
  double posterior = 0;
  std::vector<double> relation_grades;  ///< of the relations this candidate completes
};

}  // namespace

class Verifier {
 public:
  Verifier(const ClassModel& model, const ModelLibrary& library, const Catalog& catalog,
           const SegmentedScan& scan, const SpaceOracle* space, const SearchOptions& options)
      : model_(model),
        library_(library),
        catalog_(catalog),
        scan_(scan),
        space_(space),
        options_(options),
        repository_(model),
        assigned_(model.parts.size(), nullptr),
        explored_(model.parts.size(), false) {
    for (const RelationModel& r : model.relations) {
      std::vector<size_t> idx;
      for (const std::string& name : r.parts) idx.push_back(partIndex(name));
      relation_parts_.push_back(idx);
    }
    result_.class_name = model.name;
    result_.variant = model.variant;
    result_.threshold = model.threshold;
    stack_.emplace_back();  // the root: nothing mapped
  }

  bool finished() const { return stack_.empty(); }
  size_t expansions() const { return result_.stats.expansions; }

  /// P+ (eq. 3) of the mapping at the node the next step expands.
  double nextPosterior() const { return posterior(stack_.back().likelihoods, model_.prior); }

  /// Expands one node of the verification tree. Only while !finished().
  void step() {
    expand(stack_.back());
    descend();
  }

  /// The result so far of a search stopped before it finished: `undecided` with `why`
  /// (moved out: call once, instead of result()).
  ClassResult stopped(const std::string& why) {
    result_.verdict = Verdict::kUndecided;
    result_.reason = why;
    result_.parts.clear();
    return std::move(result_);
  }

  /// The result, once finished() (moved out: call once).
  ClassResult result() {
    result_.grade = std::max(result_.grade, root_grade_);
    if (accepted_) {
      result_.verdict = Verdict::kAccepted;
      result_.reason.clear();
    } else if (budget_exhausted_) {
      result_.verdict = Verdict::kUndecided;
      result_.reason =
          "search budget of " + std::to_string(options_.max_expansions) + " expansions exhausted";
    } else {
      result_.verdict = Verdict::kRejected;
      result_.reason = failure_.empty() ? "no mapping of the functional parts" : failure_;
    }
    return std::move(result_);
  }

 private:
  size_t partIndex(const std::string& name) const {
    for (size_t i = 0; i < model_.parts.size(); ++i)
      if (model_.parts[i].name == name) return i;
    return model_.parts.size();
  }

  /// Remembers why a branch failed; the deepest failure explains the verdict best.
  void fail(int depth, const std::string& why) {
    if (depth > failure_depth_ || failure_.empty()) {
      failure_depth_ = depth;
      failure_ = why;
    }
  }

  void trace(TraceStep step) {
    if (result_.trace.size() >= options_.max_trace_steps) {
      result_.trace_truncated = true;
      return;
    }
    result_.trace.push_back(std::move(step));
  }

  std::vector<const DesignPattern*> patternsOf(const PartModel& part) const {
    const DesignPatternSet* set = library_.patternsFor(part.recognizer);
    if (!set) return {};
    return selectPatterns(*set, part.design_patterns);
  }

  /// True when every part feeding `part` along a generating cue route is explored:
  /// only then are its hypotheses proposed under the cues they always get.
  bool isReady(size_t part) const {
    for (size_t g : repository_.generatingGivers(part))
      if (!explored_[g]) return false;
    return true;
  }

  /// Algorithm 2, line 1–3 for the part choice: the ready unexplored part of highest
  /// utility (arbitrary ordering: the first ready one in class-file order).
  size_t choosePart(double p_plus, double* utility_out) {
    size_t best = model_.parts.size();
    double best_u = -1;
    for (size_t i = 0; i < model_.parts.size(); ++i) {
      if (explored_[i] || !isReady(i)) continue;
      if (options_.ordering == PartOrdering::kArbitrary) {
        *utility_out = 0;
        return i;
      }
      const PartModel& part = model_.parts[i];
      const RecognizerImpl* impl = recognizerImpls().find(part.recognizer);
      const ComponentSpec* spec = catalog_.recognizers.find(part.recognizer);
      const CueSet cues = repository_.cuesFor(i, assigned_);
      const std::vector<const DesignPattern*> patterns = patternsOf(part);
      RecognizerCall call{scan_, part.params, patterns, cues, space_};
      const double n_h = impl ? impl->estimateCount(call) : 0.0;
      const double w_r = spec ? expectedWork(*spec, cues) : 1.0;
      const double u = utility(p_plus, w_r, n_h);
      if (u > best_u) {  // ties keep class-file order
        best_u = u;
        best = i;
      }
    }
    *utility_out = best_u;
    return best;
  }

  /// The recognizer's hypotheses for `part` under the cues of the mapping so far along
  /// `routes`, memoized by those cues.
  const std::vector<Hypothesis>& hypothesesOf(size_t part,
                                              CueRoutes routes = CueRoutes::kGenerating) {
    const std::string key = repository_.cueKey(part, assigned_, routes);
    if (const std::vector<Hypothesis>* known = repository_.recall(part, key)) {
      ++result_.stats.memo_hits;
      return *known;
    }
    const PartModel& p = model_.parts[part];
    const RecognizerImpl* impl = recognizerImpls().find(p.recognizer);
    std::vector<Hypothesis> hyps;
    if (impl) {
      const CueSet cues = repository_.cuesFor(part, assigned_, routes);
      const std::vector<const DesignPattern*> patterns = patternsOf(p);
      RecognizerCall call{scan_, p.params, patterns, cues, space_};
      const auto start = std::chrono::steady_clock::now();
      hyps = impl->propose(call);
      const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
      ++result_.stats.recognizer_calls;
      result_.stats.hypotheses += hyps.size();
      RecognizerWork& work = result_.stats.recognizers[p.recognizer];
      ++work.calls;
      work.seconds += took.count();
      work.hypotheses += hyps.size();
      for (const Hypothesis& h : hyps) work.accepted += h.accepted() ? 1 : 0;
      if (impl->estimateCount) work.estimated_hypotheses += impl->estimateCount(call);
      if (const ComponentSpec* spec = catalog_.recognizers.find(p.recognizer))
        work.estimated_work += expectedWork(*spec, cues);
    }
    return repository_.remember(part, key, std::move(hyps));
  }

  /// The highest P+ a mapping extending `l` could reach once every unexplored part and
  /// every relation not yet completed is realized at its best: a grade of 1 against the
  /// part's p_given_not_class, a relation's p_given_class against its p_given_not_class
  /// (factors below 1 are skipped: an optional part may be left out). Pruning on this
  /// bound, not on the partial P+, keeps exactly the complete mappings whose P+ reaches
  /// SearchOptions::min_posterior, in whatever order the parts are explored.
  double optimisticPosterior(const Likelihoods& l) const {
    Likelihoods best = l;
    for (size_t i = 0; i < model_.parts.size(); ++i)
      if (!explored_[i]) best = best.with(1.0, std::min(1.0, model_.parts[i].p_given_not_class));
    for (size_t r = 0; r < relation_parts_.size(); ++r) {
      bool complete = true;
      for (size_t i : relation_parts_[r]) complete = complete && explored_[i];
      const RelationModel& rel = model_.relations[r];
      if (!complete && rel.p_given_class > rel.p_given_not_class)
        best = best.with(rel.p_given_class, rel.p_given_not_class);
    }
    return posterior(best, model_.prior);
  }

  /// The hypotheses of the complete mapping, each re-proposed under every cue of the
  /// mapping when a checking route reaches its part (knowledge_repository.h). False
  /// with a failure recorded when one of them is no longer accepted.
  bool checkCompleteMapping(int depth, std::vector<const Hypothesis*>* checked) {
    *checked = assigned_;
    for (size_t i = 0; i < assigned_.size(); ++i) {
      const Hypothesis* h = assigned_[i];
      if (!h || !repository_.isChecked(i)) continue;
      if (repository_.cueKey(i, assigned_, CueRoutes::kAll) == repository_.cueKey(i, assigned_))
        continue;
      const Hypothesis* again = nullptr;
      for (const Hypothesis& k : hypothesesOf(i, CueRoutes::kAll))
        if (k.pattern == h->pattern && k.primitives == h->primitives) again = &k;
      if (!again || !again->accepted()) {
        fail(depth + 1, model_.parts[i].name +
                            " does not hold with the cues of the whole mapping: " +
                            (again ? again->rejection : std::string("no such hypothesis")));
        return false;
      }
      (*checked)[i] = again;
    }
    return true;
  }

  RelationResult evaluateRelation(size_t r) {
    const RelationModel& rel = model_.relations[r];
    RelationCall call{scan_, rel.params, {}, space_, {}};
    for (size_t idx : relation_parts_[r]) {
      call.roles.push_back(assigned_[idx] ? assigned_[idx]->primitives : std::vector<int>{});
      std::vector<Eigen::Vector3d> contacts, footprint;
      if (assigned_[idx])
        for (const Cue& cue : assigned_[idx]->cues_out) {
          if (cue.id == cues::kSupportTop) contacts = cue.points;
          if (cue.id == cues::kSupportFootprint) footprint = cue.points;
        }
      call.role_contacts.push_back(std::move(contacts));
      call.role_footprints.push_back(std::move(footprint));
    }
    ++result_.stats.relation_checks;
    const RelationImpl* impl = relationImpls().find(rel.relation);
    if (!impl) return fails(0, "relation '" + rel.relation + "' is not implemented");
    return impl->evaluate(call);
  }

  /// Relations completed when `part` is explored: all their parts explored, and every
  /// one realized (a relation with a part left out is not tested).
  std::vector<size_t> relationsCompletedBy(size_t part) const {
    std::vector<size_t> out;
    for (size_t r = 0; r < relation_parts_.size(); ++r) {
      const auto& idx = relation_parts_[r];
      if (std::find(idx.begin(), idx.end(), part) == idx.end()) continue;
      bool complete = true;
      for (size_t i : idx) complete = complete && (i == part || explored_[i]);
      if (complete) out.push_back(r);
    }
    return out;
  }

  bool overlapsMapping(const Hypothesis& h) const {
    for (const Hypothesis* a : assigned_) {
      if (!a) continue;
      for (int p : h.primitives)
        if (std::binary_search(a->primitives.begin(), a->primitives.end(), p)) return true;
    }
    return false;
  }

  /// The leaf grade of the mapping `mapped`, or 0 with a failure recorded.
  double leaf(const std::vector<const Hypothesis*>& mapped,
              const std::vector<double>& relation_grades, int depth) {
    double log_sum = 0;
    int n = 0;
    auto add = [&](double g) {
      log_sum += std::log(std::max(g, 1e-12));
      ++n;
    };
    for (const Hypothesis* h : mapped)
      if (h) add(h->grade);
    for (double g : relation_grades) add(g);
    if (options_.whole_object_tests) {
      for (const WholeObjectTestModel& t : model_.whole_object_tests) {
        RelationCall call{scan_, t.params, {}, space_, {}};
        std::set<size_t> bound;
        for (const std::string& name : t.parts) {
          const size_t idx = partIndex(name);
          bound.insert(idx);
          call.roles.push_back(mapped[idx] ? mapped[idx]->primitives : std::vector<int>{});
        }
        for (size_t i = 0; i < mapped.size(); ++i)
          if (mapped[i] && !bound.count(i)) call.others.push_back(mapped[i]->primitives);
        ++result_.stats.whole_object_tests;
        const RelationImpl* impl = wholeObjectTestImpls().find(t.test);
        const RelationResult r =
            impl ? impl->evaluate(call) : fails(0, "test '" + t.test + "' is not implemented");
        if (!r.holds) {
          fail(depth + 1, "whole-object test " + t.test + " failed: " + r.reason);
          return 0.0;
        }
        add(r.grade);
      }
    }
    return n ? std::exp(log_sum / n) : 0.0;
  }

  /// One node of the verification tree (Algorithm 1's recursion, kept on an explicit
  /// stack so that a search can be advanced one expansion at a time).
  struct Node {
    Likelihoods likelihoods;              ///< L+ and L- of the mapping at this node
    int depth = 0;                        ///< 0: the root
    std::vector<double> relation_grades;  ///< grades of the relations checked on the path
    bool terminal = false;                ///< a leaf, or cut by the budget: `best` is its value
    size_t part = 0;                      ///< inner nodes: the functional part explored here
    double utility = 0;                   ///< U of that part when it was chosen
    std::vector<Candidate> candidates;
    size_t next = 0;  ///< the next candidate to explore
    double best = 0;  ///< the best grade found below
    size_t step = 0;  ///< trace index of the candidate being explored
  };

  /// Expands the top node: a leaf is graded, an inner node chooses its part (Algorithm
  /// 2) and the candidates extending the mapping by it, in decreasing P+.
  void expand(Node& n) {
    if (++result_.stats.expansions > options_.max_expansions) {
      budget_exhausted_ = true;
      n.terminal = true;
      return;
    }
    const Likelihoods& l = n.likelihoods;
    const int depth = n.depth;
    const double p_plus = posterior(l, model_.prior);
    if (std::all_of(explored_.begin(), explored_.end(), [](bool e) { return e; })) {
      n.terminal = true;
      std::vector<const Hypothesis*> mapped;
      const double g =
          checkCompleteMapping(depth, &mapped) ? leaf(mapped, n.relation_grades, depth) : 0.0;
      if (g > 0 && g <= model_.threshold)
        fail(depth + 1, "best mapping grades " + fmt3(g) + ", not above the threshold " +
                            fmt3(model_.threshold));
      if (g > result_.grade || (g > 0 && g == result_.grade && !accepted_)) {
        result_.grade = g;
        result_.posterior = p_plus;
        result_.parts.clear();
        for (size_t i = 0; i < model_.parts.size(); ++i) {
          PartAssignment a;
          a.part = model_.parts[i].name;
          a.found = assigned_[i] != nullptr;
          if (a.found) a.hypothesis = *mapped[i];
          result_.parts.push_back(std::move(a));
        }
        result_.explored_order = path_;
      }
      if (g > model_.threshold) accepted_ = true;
      n.best = g;
      return;
    }

    // Algorithm 2: the part of highest utility, its hypotheses in decreasing P+.
    double u = 0;
    const size_t part = choosePart(p_plus, &u);
    n.part = part;
    n.utility = u;
    const PartModel& pm = model_.parts[part];
    const std::vector<Hypothesis>& hyps = hypothesesOf(part);
    explored_[part] = true;
    const std::vector<size_t> completed = relationsCompletedBy(part);

    std::vector<Candidate>& candidates = n.candidates;
    std::string first_drop;
    size_t accepted_count = 0;
    for (const Hypothesis& h : hyps) {
      if (!h.accepted()) continue;
      ++accepted_count;
      if (overlapsMapping(h)) {
        if (first_drop.empty()) first_drop = "its hypotheses reuse primitive parts already mapped";
        continue;
      }
      Candidate c;
      c.hypothesis = &h;
      c.likelihoods = l.with(h.grade, pm.p_given_not_class);
      assigned_[part] = &h;
      bool ok = true;
      for (size_t r : completed) {
        const RelationModel& rel = model_.relations[r];
        const RelationResult rr = evaluateRelation(r);
        if (!rr.holds) {
          if (first_drop.empty())
            first_drop = "relation " + relationLabel(rel) + " does not hold: " + rr.reason;
          ok = false;
          break;
        }
        c.likelihoods = c.likelihoods.with(rel.p_given_class, rel.p_given_not_class);
        c.relation_grades.push_back(rr.grade);
      }
      assigned_[part] = nullptr;
      if (!ok) continue;
      c.posterior = posterior(c.likelihoods, model_.prior);
      const double reachable = optimisticPosterior(c.likelihoods);
      if (reachable < options_.min_posterior) {
        if (first_drop.empty())
          first_drop = "P+ " + fmt3(c.posterior) + " cannot reach " + fmt3(options_.min_posterior);
        continue;
      }
      candidates.push_back(std::move(c));
    }
    std::stable_sort(
        candidates.begin(), candidates.end(),
        [](const Candidate& a, const Candidate& b) { return a.posterior > b.posterior; });
    if (pm.optional) {
      Candidate skip;
      skip.likelihoods = l;
      skip.posterior = p_plus;
      candidates.push_back(skip);
    }
    if (candidates.empty()) {
      std::string why = pm.name + ": ";
      if (accepted_count == 0) {
        why += "no hypothesis";
        for (const Hypothesis& h : hyps)
          if (!h.accepted()) {
            why += " (best rejected: " + h.rejection + ")";
            break;
          }
      } else {
        why += std::to_string(accepted_count) + " hypotheses, none fits the mapping: " + first_drop;
      }
      fail(depth, why);
      trace({depth, pm.name, "", {}, 0, p_plus, u, "failed: " + why});
    }
    path_.push_back(pm.name);
  }

  /// After an expansion: descends into the next candidate of the deepest node that has
  /// one, finishing (and passing the best grade up from) every node that is done. A
  /// node is done when its candidates are exhausted, a grade above the threshold was
  /// found below it, or the budget ran out.
  void descend() {
    while (!stack_.empty()) {
      Node& n = stack_.back();
      if (!n.terminal && n.next < n.candidates.size() && !(n.best > model_.threshold) &&
          !budget_exhausted_) {
        const Candidate& c = n.candidates[n.next++];
        assigned_[n.part] = c.hypothesis;
        Node child;
        child.likelihoods = c.likelihoods;
        child.depth = n.depth + 1;
        child.relation_grades = n.relation_grades;
        child.relation_grades.insert(child.relation_grades.end(), c.relation_grades.begin(),
                                     c.relation_grades.end());
        n.step = result_.trace.size();
        trace({n.depth, model_.parts[n.part].name,
               c.hypothesis ? c.hypothesis->pattern : "(absent)",
               c.hypothesis ? c.hypothesis->primitives : std::vector<int>{},
               c.hypothesis ? c.hypothesis->grade : 0.0, c.posterior, n.utility, "explored"});
        stack_.push_back(std::move(child));  // invalidates n
        return;
      }
      const double value = n.best;
      if (!n.terminal) {
        path_.pop_back();
        explored_[n.part] = false;
      }
      stack_.pop_back();
      if (stack_.empty()) {
        root_grade_ = value;
        return;
      }
      Node& parent = stack_.back();
      if (parent.step < result_.trace.size())
        result_.trace[parent.step].outcome =
            value > model_.threshold ? "accepted leaf below" : "explored";
      parent.best = std::max(parent.best, value);
      assigned_[parent.part] = nullptr;
    }
  }

  const ClassModel& model_;
  const ModelLibrary& library_;
  const Catalog& catalog_;
  const SegmentedScan& scan_;
  const SpaceOracle* space_;
  const SearchOptions& options_;
  KnowledgeRepository repository_;
  std::vector<std::vector<size_t>> relation_parts_;
  std::vector<const Hypothesis*> assigned_;
  std::vector<bool> explored_;
  std::vector<std::string> path_;
  std::vector<Node> stack_;  ///< the path from the root; the top is not yet expanded
  double root_grade_ = 0;    ///< the best grade found, once the stack is empty
  ClassResult result_;
  bool accepted_ = false;
  bool budget_exhausted_ = false;
  std::string failure_;
  int failure_depth_ = -1;
};

ClassResult verifyClass(const ClassModel& model, const ModelLibrary& library,
                        const Catalog& catalog, const SegmentedScan& scan, const SpaceOracle* space,
                        const SearchOptions& options) {
  ClassVerification v(model, library, catalog, scan, space, options);
  while (!v.finished()) v.step();
  return v.result();
}

ClassVerification::ClassVerification(const ClassModel& model, const ModelLibrary& library,
                                     const Catalog& catalog, const SegmentedScan& scan,
                                     const SpaceOracle* space, const SearchOptions& options)
    : verifier_(std::make_unique<Verifier>(model, library, catalog, scan, space, options)) {}

ClassVerification::~ClassVerification() = default;
ClassVerification::ClassVerification(ClassVerification&&) noexcept = default;
ClassVerification& ClassVerification::operator=(ClassVerification&&) noexcept = default;

bool ClassVerification::finished() const { return verifier_->finished(); }
double ClassVerification::nextPosterior() const { return verifier_->nextPosterior(); }
void ClassVerification::step() { verifier_->step(); }
ClassResult ClassVerification::result() { return verifier_->result(); }
ClassResult ClassVerification::stopped(const std::string& why) { return verifier_->stopped(why); }
size_t ClassVerification::expansions() const { return verifier_->expansions(); }

}  // namespace fclass
