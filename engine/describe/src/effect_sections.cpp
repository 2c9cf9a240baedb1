#include "effect_sections.hpp"

#include <cctype>
#include <set>

#include "tessera/core/text.hpp"
#include "tessera/describe/schema_reader.hpp"

namespace tessera::describe::detail {

bool isIdentifier(const std::string& name) {
    bool ok = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0]));
    for (char c : name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    return ok;
}

namespace {

bool readEnumValues(const Node& axis, const Node* values, AxisDesc& a, Diagnostics& d) {
    if (!values) {
        d.error(axis.pos(), "axis '" + a.name + "' is missing the required key 'values'");
        return false;
    }
    if (!values->isSequence() || values->size() < 1 || values->size() > 16) {
        d.error(values->pos(), "values of an enum axis must be a list of 1 to 16 names");
        return false;
    }
    std::set<std::string> seen;
    for (const Node& v : values->items()) {
        if (!v.isScalar() || !isIdentifier(v.text())) d.error(v.pos(), "enum value must be an identifier");
        else if (!seen.insert(v.text()).second) d.error(v.pos(), "enum value '" + v.text() + "' is listed twice");
        a.values.push_back(v.text());
    }
    return true;
}

bool readIntRange(const Node& axis, const Node* range, AxisDesc& a, Diagnostics& d) {
    if (!range) {
        d.error(axis.pos(), "axis '" + a.name + "' is missing the required key 'range'");
        return false;
    }
    const auto bounds = readFloats(*range, 2, d);
    if (!bounds) return false;
    const int low = static_cast<int>((*bounds)[0]), high = static_cast<int>((*bounds)[1]);
    if (low > high || high - low > 15) {
        d.error(range->pos(), "an int axis covers 1 to 16 values (range [low, high] with low <= high)");
        return false;
    }
    for (int i = low; i <= high; ++i) a.values.push_back(std::to_string(i));
    return true;
}

std::optional<AxisDesc> readAxis(const Node& key, const Node& node, Diagnostics& d) {
    AxisDesc a;
    a.name = key.text();
    a.pos = key.pos();
    if (!isIdentifier(a.name)) d.error(key.pos(), "axis name '" + a.name + "' is not a GLSL identifier");
    if (startsWith(a.name, "TESSERA_")) d.error(key.pos(), "axis names starting with TESSERA_ are reserved for the engine");
    MapReader r(node, d, "axis '" + a.name + "'", {"type", "values", "range", "default", "description"});
    if (!r.valid()) return std::nullopt;
    (void)r.optional("description");
    const Node* typeNode = r.required("type");
    if (!typeNode) return std::nullopt;
    const auto type = readEnum<AxisType>(*typeNode, "axis type", d);
    if (!type) return std::nullopt;
    a.type = *type;
    const Node* values = r.optional("values");
    const Node* range = r.optional("range");
    if (a.type == AxisType::Bool) a.values = {"false", "true"};
    else if (!(a.type == AxisType::Enum ? readEnumValues(node, values, a, d) : readIntRange(node, range, a, d))) return std::nullopt;
    if (a.type != AxisType::Enum && values) d.error(values->pos(), "only enum axes take 'values'");
    if (a.type != AxisType::Int && range) d.error(range->pos(), "only int axes take 'range'");
    if (const Node* n = r.optional("default")) {
        std::string wanted = n->text();
        if (a.type == AxisType::Bool)
            if (auto b = readBool(*n, d)) wanted = *b ? "true" : "false";
        bool found = false;
        for (std::size_t i = 0; i < a.values.size() && n->isScalar(); ++i)
            if (a.values[i] == wanted) {
                a.defaultIndex = i;
                found = true;
            }
        if (!found && n->isScalar() && a.type != AxisType::Bool)
            d.error(n->pos(), "default '" + n->text() + "' of axis '" + a.name + "' is not one of its values (" + joinList(a.values) + ")");
    }
    return a;
}

}  // namespace

std::vector<AxisDesc> readAxes(const Node& node, Diagnostics& d) {
    std::vector<AxisDesc> out;
    if (!node.isMap()) {
        d.error(node.pos(), "axes must be a mapping of NAME: {type, ...}");
        return out;
    }
    for (std::size_t i = 0; i < node.size(); ++i)
        if (auto a = readAxis(node.keys()[i], node.items()[i], d)) out.push_back(std::move(*a));
    return out;
}

std::vector<DescriptorTest> readTests(const Node& node, Diagnostics& d) {
    std::vector<DescriptorTest> out;
    if (!node.isSequence()) {
        d.error(node.pos(), "tests must be a list");
        return out;
    }
    for (const Node& item : node.items()) {
        DescriptorTest t;
        t.pos = item.pos();
        MapReader r(item, d, "test", {"name", "mesh", "camera", "parameters", "size", "expect", "tolerance", "min_matching"});
        if (!r.valid()) continue;
        if (const Node* n = r.required("name"))
            if (auto s = readString(*n, d)) {
                t.name = *s;
                bool ok = !t.name.empty();
                for (char c : t.name) ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
                if (!ok) d.error(n->pos(), "test name '" + t.name + "' must be letters, digits, '_' or '-' (it names the golden image)");
            }
        if (const Node* n = r.required("mesh")) t.mesh = toJsonText(*n);
        if (const Node* n = r.optional("camera")) t.camera = toJsonText(*n);
        if (const Node* n = r.optional("parameters")) {
            if (!n->isMap()) d.error(n->pos(), "test parameters must be a mapping of name to value");
            t.parameters = toJsonText(*n);
            for (const Node& key : n->keys()) t.parameterKeys.emplace_back(key.text(), key.pos());
        }
        if (const Node* n = r.optional("size"))
            if (auto v = readFloats(*n, 2, d)) {
                t.width = static_cast<int>((*v)[0]);
                t.height = static_cast<int>((*v)[1]);
                t.sizePos = n->pos();
            }
        if (const Node* n = r.optional("expect"))
            if (auto s = readString(*n, d)) t.expected = *s;
        if (const Node* n = r.optional("tolerance"))
            if (auto v = readInt(*n, d)) {
                t.tolerance = *v;
                t.tolerancePos = n->pos();
            }
        if (const Node* n = r.optional("min_matching"))
            if (auto v = readNumber(*n, d)) {
                t.minMatching = *v;
                t.minMatchingPos = n->pos();
            }
        out.push_back(std::move(t));
    }
    return out;
}

void checkSections(const EffectDesc& e, Diagnostics& d) {
    std::set<std::string> axisNames;
    for (const AxisDesc& a : e.axes) {
        if (!axisNames.insert(a.name).second) d.error(a.pos, "axis '" + a.name + "' is declared twice");
        for (const Define& def : e.defines)
            if (def.name == a.name) d.error(def.pos, "'" + a.name + "' is both a define and an axis; an axis already defines it");
    }
    for (const ParameterDesc& p : e.parameters) {
        const AxisDesc* a = p.define.empty() ? nullptr : e.axis(p.define);
        if (!a) continue;
        const bool typeOk = p.type == ParamType::Bool ? a->type == AxisType::Bool : a->type != AxisType::Bool;
        if (!typeOk) {
            d.add({Severity::Error, p.pos, "parameter '" + p.name + "' (" + paramTypeKey(p.type) + ") maps to axis '" + a->name + "' of another type", {a->pos}, {}});
            continue;
        }
        const std::string value = std::to_string(static_cast<int>(p.defaultValue[0]));
        bool inDomain = false;
        for (std::size_t i = 0; i < a->values.size(); ++i) inDomain = inDomain || a->defineValue(i) == value;
        if (!inDomain) d.add({Severity::Error, p.pos, "default of '" + p.name + "' is outside the values of axis '" + a->name + "'", {a->pos}, {}});
    }
    const std::size_t permutations = axisPermutationCount(e);
    if (e.variantBudget > 0 && permutations > static_cast<std::size_t>(e.variantBudget))
        d.warning(e.variantBudgetPos, "the axes make " + std::to_string(permutations) + " permutations but variant_budget is " +
                                          std::to_string(e.variantBudget) + ": only the first " + std::to_string(e.variantBudget) +
                                          " can be compiled, tested and validated");
    std::set<std::string> testNames;
    std::vector<std::string> parameterNames;
    for (const ParameterDesc& p : e.parameters) parameterNames.push_back(p.name);
    for (const DescriptorTest& t : e.tests) {
        if (!t.name.empty() && !testNames.insert(t.name).second) d.error(t.pos, "test '" + t.name + "' is declared twice");
        // Checked here so a typo points at the descriptor, not at the material the test suite generates.
        for (const auto& [name, pos] : t.parameterKeys) {
            if (e.parameter(name)) continue;
            std::string message = "test '" + t.name + "' sets '" + name + "', which is not a parameter of this effect";
            if (auto s = nearest(name, parameterNames)) message += " (did you mean '" + *s + "'?)";
            d.error(pos, message);
        }
    }
}

}  // namespace tessera::describe::detail
