#include "engine/relations/builtin_relations.h"

#include "engine/relations/above.h"
#include "engine/relations/all_connected_to.h"
#include "engine/relations/clear_above.h"
#include "engine/relations/connected.h"
#include "engine/relations/explains_object.h"
#include "engine/relations/normals_perpendicular.h"
#include "engine/relations/parallel.h"
#include "engine/relations/perpendicular.h"
#include "engine/relations/relation.h"
#include "engine/relations/room_for_sitter.h"
#include "engine/relations/similar_size.h"
#include "engine/relations/supports_stably.h"

namespace fclass {

void addBuiltinRelations(Catalog& catalog) {
  for (ComponentSpec (*declare)() :
       {aboveSpec, connectedSpec, normalsPerpendicularSpec, parallelSpec, perpendicularSpec,
        similarSizeSpec, supportsStablySpec, allConnectedToSpec, clearAboveSpec, roomForSitterSpec,
        explainsObjectSpec})
    catalog.add(declare());
}

const Registry<RelationImpl>& relationImpls() {
  static const Registry<RelationImpl> registry = [] {
    Registry<RelationImpl> r;
    for (RelationImpl (*impl)() : {aboveImpl, connectedImpl, normalsPerpendicularImpl, parallelImpl,
                                   perpendicularImpl, similarSizeImpl, supportsStablyImpl}) {
      RelationImpl i = impl();
      r.add(i.id, i);
    }
    return r;
  }();
  return registry;
}

const Registry<RelationImpl>& wholeObjectTestImpls() {
  static const Registry<RelationImpl> registry = [] {
    Registry<RelationImpl> r;
    for (RelationImpl (*impl)() :
         {allConnectedToImpl, clearAboveImpl, roomForSitterImpl, explainsObjectImpl}) {
      RelationImpl i = impl();
      r.add(i.id, i);
    }
    return r;
  }();
  return registry;
}

}  // namespace fclass
