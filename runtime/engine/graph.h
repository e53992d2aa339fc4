#pragma once
// The scene's nodes and references as a checked, ordered graph: every reference resolves, port
// types agree, there is no cycle. Data only; the Evaluator runs it.
#include <string>
#include <vector>

#include "runtime/engine/scene.h"

namespace mgr {

struct Edge {
    std::string from;  // producing node
    std::string port;  // its output
    PortType type;
    std::string to;    // consuming node
    std::string key;   // the consumer's parameter (dotted)
    std::size_t index = 0;  // position in a list-valued parameter
    std::string field;      // where the reference is written: key, or key.index for lists
};

class Graph {
public:
    // Throws SceneError for dangling references, unknown ports, wrong port types and cycles.
    static Graph build(const Scene& scene);

    const std::vector<std::string>& order() const { return order_; }  // producers first
    const std::vector<Edge>& edges() const { return edges_; }
    std::vector<const Edge*> inputsOf(const std::string& id) const;
    // `targets` and everything they depend on, in evaluation order.
    std::vector<std::string> closure(const std::vector<std::string>& targets) const;
    // Graphviz text: nodes labelled "id\ntype", edges labelled with the parameter.
    std::string toDot(const Scene& scene) const;

private:
    std::vector<std::string> order_;
    std::vector<Edge> edges_;
};

// "ct" -> {"ct", ""}; "pelvis.dose" -> {"pelvis", "dose"}.
std::pair<std::string, std::string> splitReference(const std::string& reference);
// The port a reference names, or `fallback` (the first output) for a bare id.
std::string splitReferencePort(const std::string& reference, const std::string& fallback);

}  // namespace mgr
