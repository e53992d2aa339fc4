#pragma once
// One self-contained JSON Schema for editors (`mgr schema`, schemas/editor.schema.json): the
// scene schema with each node type's schema chosen by the node's `type`, so that a YAML
// language server completes and checks node parameters as `mgr validate` does.
#include "runtime/engine/yaml_json.h"

namespace mgr {

// common.schema.json's definitions and every node type's schema (its file, or what its
// schema hook gives a node with no parameters) under $defs, every relative $ref rewritten to
// point inside the document.
Json editorSchema();

}  // namespace mgr
