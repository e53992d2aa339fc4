#include "runtime/engine/graph.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "runtime/base/text.h"

namespace mgr {

std::pair<std::string, std::string> splitReference(const std::string& reference)
{
    const size_t dot = reference.find('.');
    if (dot == std::string::npos) return {reference, ""};
    return {reference.substr(0, dot), reference.substr(dot + 1)};
}

std::string splitReferencePort(const std::string& reference, const std::string& fallback)
{
    const std::string port = splitReference(reference).second;
    return port.empty() ? fallback : port;
}

namespace {

std::string acceptedText(const std::vector<PortType>& accepts)
{
    std::vector<std::string> names;
    for (PortType t : accepts) names.push_back(t.name());
    return join(names, " or ");
}

std::vector<std::string> outputNames(const NodePorts& ports)
{
    std::vector<std::string> names;
    for (const auto& o : ports.outputs) names.push_back(o.name);
    return names;
}

// The references written in one input parameter, with their list positions.
std::vector<std::pair<std::string, size_t>> referencesIn(const Scene& scene, const NodeSpec& node, const InputDecl& in)
{
    const Json* value = jsonAt(node.params, split(in.key, '.'));
    std::vector<std::pair<std::string, size_t>> refs;
    if (!value || value->is_null()) {
        if (in.arity == Arity::One) throw scene.error(node, in.key, "missing input (" + acceptedText(in.accepts) + ")");
        return refs;
    }
    if (value->is_string()) refs.emplace_back(value->get<std::string>(), 0);
    else if (value->is_array())
        for (size_t i = 0; i < value->size(); ++i) {
            if (!(*value)[i].is_string()) throw scene.error(node, in.key + "." + std::to_string(i), "expected a node id");
            refs.emplace_back((*value)[i].get<std::string>(), i);
        }
    else
        throw scene.error(node, in.key, "expected a node id");
    return refs;
}

Edge resolveReference(const Scene& scene, const NodeSpec& node, const InputDecl& in, const std::string& ref,
                      size_t index)
{
    const std::string field = in.arity == Arity::Many ? in.key + "." + std::to_string(index) : in.key;
    const auto [id, port] = splitReference(ref);
    const NodeSpec* source = scene.find(id);
    if (!source) throw scene.error(node, field, "no node named '" + id + "'" + didYouMean(id, scene.ids()));
    const NodePorts sourcePorts = portsOf(*source, scene);
    const OutputDecl* output = sourcePorts.output(port);
    if (!output) {
        const auto names = outputNames(sourcePorts);
        throw scene.error(node, field,
                          "node '" + id + "' (" + source->type + ") has no output '" + port + "'" +
                              didYouMean(port, names) + "; it has: " + join(names, ", "));
    }
    if (std::find(in.accepts.begin(), in.accepts.end(), output->type) == in.accepts.end())
        throw scene.error(node, field,
                          "expects " + acceptedText(in.accepts) + ", but '" + ref + "' (" + source->type +
                              ") outputs " + output->type.name());
    if (!in.valueType.empty() && !output->valueType.empty() && in.valueType != output->valueType)
        throw scene.error(node, field, "expects a " + in.valueType + ", but '" + ref + "' is a " + output->valueType);
    return Edge{id, output->name, output->type, node.id, in.key, index, field};
}

// Depth-first search; on a back edge, reports the cycle at the reference that closes it.
class CycleFinder {
public:
    CycleFinder(const Scene& scene, const std::vector<Edge>& edges) : scene_(scene)
    {
        for (const auto& e : edges) consumers_[e.from].push_back(&e);
    }

    void run()
    {
        for (const auto& n : scene_.nodes)
            if (state_[n.id] == 0) visit(n.id);
    }

private:
    // Iterative: a scene's chain of nodes may be longer than the stack is deep.
    void visit(const std::string& root)
    {
        struct Frame {
            std::string id;
            size_t next = 0;  // the next of its consumers to follow
        };
        std::vector<Frame> frames{{root}};
        state_[root] = 1;
        stack_.push_back(root);
        while (!frames.empty()) {
            Frame& f = frames.back();
            const auto& edges = consumers_[f.id];
            if (f.next == edges.size()) {
                state_[f.id] = 2;
                stack_.pop_back();
                frames.pop_back();
                continue;
            }
            const Edge* e = edges[f.next++];
            if (state_[e->to] == 1) fail(*e);
            if (state_[e->to] == 0) {
                state_[e->to] = 1;
                stack_.push_back(e->to);
                frames.push_back({e->to});
            }
        }
    }

    [[noreturn]] void fail(const Edge& closing) const
    {
        // The data flows producer -> consumer; print it in that direction, starting at the consumer.
        const auto start = std::find(stack_.begin(), stack_.end(), closing.to);
        std::vector<std::string> path(start, stack_.end());
        path.push_back(closing.to);
        if (path.size() > 12) {  // a long loop: its ends, and how many between
            const size_t between = path.size() - 10;
            path.erase(path.begin() + 5, path.end() - 5);
            path.insert(path.begin() + 5, "(" + std::to_string(between) + " more)");
        }
        // Name the reference that closes the loop: the parameter of the node that consumes.
        const NodeSpec& consumer = *scene_.find(closing.to);
        throw scene_.error(consumer, closing.field, "cycle: " + join(path, " -> "));
    }

    const Scene& scene_;
    std::map<std::string, std::vector<const Edge*>> consumers_;
    std::map<std::string, int> state_;  // 0 unvisited, 1 on the stack, 2 done
    std::vector<std::string> stack_;
};

std::vector<std::string> topologicalOrder(const Scene& scene, const std::vector<Edge>& edges)
{
    // Kahn's algorithm, taking ready nodes in file order so the order is deterministic.
    std::map<std::string, int> pending;
    std::map<std::string, size_t> position;
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        pending[scene.nodes[i].id] = 0;
        position[scene.nodes[i].id] = i;
    }
    std::map<std::string, std::vector<const Edge*>> consumers;
    for (const auto& e : edges) ++pending[e.to], consumers[e.from].push_back(&e);
    std::set<std::pair<size_t, std::string>> ready;
    for (const auto& [id, count] : pending)
        if (count == 0) ready.insert({position[id], id});
    std::vector<std::string> order;
    while (!ready.empty()) {
        const std::string id = ready.begin()->second;
        ready.erase(ready.begin());
        order.push_back(id);
        for (const Edge* e : consumers[id])
            if (--pending[e->to] == 0) ready.insert({position[e->to], e->to});
    }
    return order;
}

}  // namespace

Graph Graph::build(const Scene& scene)
{
    Graph g;
    for (const NodeSpec& node : scene.nodes)
        for (const InputDecl& in : portsOf(node, scene).inputs)
            for (const auto& [ref, index] : referencesIn(scene, node, in))
                g.edges_.push_back(resolveReference(scene, node, in, ref, index));
    CycleFinder(scene, g.edges_).run();
    g.order_ = topologicalOrder(scene, g.edges_);
    return g;
}

std::vector<const Edge*> Graph::inputsOf(const std::string& id) const
{
    std::vector<const Edge*> out;
    for (const auto& e : edges_)
        if (e.to == id) out.push_back(&e);
    return out;
}

std::vector<std::string> Graph::closure(const std::vector<std::string>& targets) const
{
    std::set<std::string> needed(targets.begin(), targets.end());
    // Walk the order backwards: a node's producers come before it, so one pass suffices.
    for (auto it = order_.rbegin(); it != order_.rend(); ++it)
        if (needed.count(*it))
            for (const Edge* e : inputsOf(*it)) needed.insert(e->from);
    std::vector<std::string> out;
    for (const auto& id : order_)
        if (needed.count(id)) out.push_back(id);
    return out;
}

std::string Graph::toDot(const Scene& scene) const
{
    std::ostringstream out;
    out << "digraph scene {\n  rankdir=LR;\n  node [shape=box, fontname=\"Helvetica\"];\n";
    for (const auto& id : order_) out << "  \"" << id << "\" [label=\"" << id << "\\n" << scene.find(id)->type << "\"];\n";
    for (const auto& e : edges_) {
        out << "  \"" << e.from << "\" -> \"" << e.to << "\" [label=\"" << e.key;
        if (!e.port.empty()) out << " (" << e.port << ")";
        out << "\"];\n";
    }
    out << "}\n";
    return out.str();
}

}  // namespace mgr
