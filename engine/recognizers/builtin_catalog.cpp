#include "engine/recognizers/builtin_catalog.h"

#include "engine/recognizers/central_axis.h"
#include "engine/recognizers/container.h"
#include "engine/recognizers/handle.h"
#include "engine/recognizers/leg.h"
#include "engine/recognizers/off_ground_support.h"
#include "engine/recognizers/placeable.h"
#include "engine/recognizers/recognizer.h"
#include "engine/recognizers/stabilizer.h"
#include "engine/recognizers/support_to_ground.h"
#include "engine/recognizers/wing.h"
#include "engine/relations/builtin_relations.h"

namespace fclass {

void addBuiltinRecognizers(Catalog& catalog) {
  for (ComponentSpec (*declare)() :
       {centralAxisSpec, containerSpec, handleSpec, legSpec, offGroundSupportSpec, placeableSpec,
        stabilizerSpec, supportToGroundSpec, wingSpec})
    catalog.add(declare());
}

const Catalog& builtinCatalog() {
  static const Catalog catalog = [] {
    Catalog c;
    addBuiltinRecognizers(c);
    addBuiltinRelations(c);
    return c;
  }();
  return catalog;
}

const Registry<RecognizerImpl>& recognizerImpls() {
  static const Registry<RecognizerImpl> registry = [] {
    Registry<RecognizerImpl> r;
    for (RecognizerImpl (*impl)() :
         {centralAxisImpl, containerImpl, handleImpl, legImpl, offGroundSupportImpl, placeableImpl,
          stabilizerImpl, supportToGroundImpl, wingImpl}) {
      RecognizerImpl i = impl();
      r.add(i.id, i);
    }
    return r;
  }();
  return registry;
}

}  // namespace fclass
