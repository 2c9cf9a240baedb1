#include "tessera/describe/json_schema.hpp"

#include <filesystem>
#include <regex>
#include <set>

#include "tessera/core/text.hpp"
#include "tessera/describe/schema_reader.hpp"

namespace tessera::describe {

namespace {

const std::set<std::string> kAnnotations = {"$schema", "$id", "$comment", "title", "description", "markdownDescription", "default", "examples"};
const std::set<std::string> kKeywords = {"type", "enum", "const", "properties", "required", "additionalProperties", "patternProperties",
                                         "items", "minItems", "maxItems", "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum",
                                         "pattern", "anyOf", "oneOf", "allOf", "if", "then", "else", "$ref", "$defs"};

std::string found(const Node& node) {
    if (node.isScalar()) return "'" + node.text() + "'";
    return Node::kindName(node.kind());
}

bool isBoolean(const Node& n) {
    Diagnostics ignored;
    return n.isScalar() && readBool(n, ignored).has_value();
}
bool isInteger(const Node& n) {
    Diagnostics ignored;
    return n.isScalar() && readInt(n, ignored).has_value();
}
bool isNumber(const Node& n) {
    Diagnostics ignored;
    return n.isScalar() && readNumber(n, ignored).has_value();
}

bool hasType(const Node& value, const std::string& type) {
    if (type == "object") return value.isMap();
    if (type == "array") return value.isSequence();
    if (type == "null") return value.isNull();
    if (type == "boolean") return isBoolean(value);
    if (type == "integer") return isInteger(value);
    if (type == "number") return isNumber(value);
    if (type == "string") return value.isScalar() && (value.quoted() || (!isNumber(value) && !isBoolean(value)));
    return false;
}

// Scalars compare by text (both documents spell booleans and numbers the same way in our files); a
// number compares by value so 1 and 1.0 are equal.
bool sameScalar(const Node& a, const Node& b) {
    if (!a.isScalar() || !b.isScalar()) return false;
    if (isNumber(a) && isNumber(b) && !a.quoted() && !b.quoted()) {
        Diagnostics ignored;
        return *readNumber(a, ignored) == *readNumber(b, ignored);
    }
    return a.text() == b.text();
}

double number(const Node& n) {
    Diagnostics ignored;
    return readNumber(n, ignored).value_or(0.0);
}

class Validator {
public:
    explicit Validator(const Node& root) : mRoot(root) {}

    void check(const Node& schema, const Node& value, Diagnostics& d, int depth) const {
        if (depth > 64) {
            d.error(value.pos(), "schema nesting too deep (a $ref cycle?)");
            return;
        }
        if (schema.isScalar()) {  // boolean schemas
            if (schema.text() == "false") d.error(value.pos(), "no value is allowed here, found " + found(value));
            return;
        }
        if (const Node* ref = schema.find("$ref")) {
            if (const Node* target = resolve(ref->text())) check(*target, value, d, depth + 1);
        }
        if (!checkType(schema, value, d)) return;  // the rest would only repeat the same mistake
        checkValue(schema, value, d);
        if (value.isMap()) checkObject(schema, value, d, depth);
        if (value.isSequence()) checkArray(schema, value, d, depth);
        checkCombinations(schema, value, d, depth);
    }

    [[nodiscard]] const Node* resolve(const std::string& ref) const {
        if (ref == "#") return &mRoot;
        const std::string prefix = "#/$defs/";
        if (!startsWith(ref, prefix)) return nullptr;
        const Node* defs = mRoot.find("$defs");
        return defs ? defs->find(ref.substr(prefix.size())) : nullptr;
    }

private:
    bool checkType(const Node& schema, const Node& value, Diagnostics& d) const {
        const Node* type = schema.find("type");
        if (!type) return true;
        std::vector<std::string> names;
        if (type->isSequence())
            for (const Node& t : type->items()) names.push_back(t.text());
        else
            names.push_back(type->text());
        for (const std::string& t : names)
            if (hasType(value, t)) return true;
        d.error(value.pos(), "expected " + joinList(names, " or ") + ", found " + found(value));
        return false;
    }

    void checkValue(const Node& schema, const Node& value, Diagnostics& d) const {
        if (const Node* c = schema.find("const"); c && !sameScalar(*c, value))
            d.error(value.pos(), "expected '" + c->text() + "', found " + found(value));
        if (const Node* e = schema.find("enum")) {
            bool match = false;
            std::vector<std::string> names;
            for (const Node& option : e->items()) {
                match = match || sameScalar(option, value);
                names.push_back(option.text());
            }
            if (!match) d.error(value.pos(), "unknown value " + found(value) + " (expected: " + joinList(names) + ")");
        }
        if (isNumber(value) && !value.quoted()) {
            const double v = number(value);
            if (const Node* m = schema.find("minimum"); m && v < number(*m)) d.error(value.pos(), value.text() + " is below the minimum " + m->text());
            if (const Node* m = schema.find("maximum"); m && v > number(*m)) d.error(value.pos(), value.text() + " is above the maximum " + m->text());
            if (const Node* m = schema.find("exclusiveMinimum"); m && v <= number(*m))
                d.error(value.pos(), value.text() + " must be greater than " + m->text());
            if (const Node* m = schema.find("exclusiveMaximum"); m && v >= number(*m))
                d.error(value.pos(), value.text() + " must be less than " + m->text());
        }
        if (const Node* p = schema.find("pattern"); p && value.isScalar() && !std::regex_search(value.text(), std::regex(p->text())))
            d.error(value.pos(), found(value) + " does not match the pattern " + p->text());
    }

    void checkObject(const Node& schema, const Node& value, Diagnostics& d, int depth) const {
        const Node* properties = schema.find("properties");
        const Node* patterns = schema.find("patternProperties");
        const Node* additional = schema.find("additionalProperties");
        if (const Node* required = schema.find("required"))
            for (const Node& key : required->items())
                if (!value.find(key.text())) d.error(value.pos(), "missing the required key '" + key.text() + "'");
        std::vector<std::string> known;
        if (properties)
            for (const Node& k : properties->keys()) known.push_back(k.text());
        for (std::size_t i = 0; i < value.size(); ++i) {
            const Node& key = value.keys()[i];
            const Node& item = value.items()[i];
            bool matched = false;
            if (const Node* p = properties ? properties->find(key.text()) : nullptr) {
                check(*p, item, d, depth + 1);
                matched = true;
            }
            for (std::size_t j = 0; patterns && j < patterns->size(); ++j)
                if (std::regex_search(key.text(), std::regex(patterns->keys()[j].text()))) {
                    check(patterns->items()[j], item, d, depth + 1);
                    matched = true;
                }
            if (matched || !additional) continue;
            if (additional->isScalar() && additional->text() == "false") {
                std::string message = "unknown key '" + key.text() + "'";
                if (auto s = nearest(key.text(), known)) message += " (did you mean '" + *s + "'?)";
                else if (!known.empty()) message += " (expected one of: " + joinList(known) + ")";
                d.error(key.pos(), message);
            } else {
                check(*additional, item, d, depth + 1);
            }
        }
    }

    void checkArray(const Node& schema, const Node& value, Diagnostics& d, int depth) const {
        if (const Node* m = schema.find("minItems"); m && value.size() < static_cast<std::size_t>(number(*m)))
            d.error(value.pos(), "expected at least " + m->text() + " items, found " + std::to_string(value.size()));
        if (const Node* m = schema.find("maxItems"); m && value.size() > static_cast<std::size_t>(number(*m)))
            d.error(value.pos(), "expected at most " + m->text() + " items, found " + std::to_string(value.size()));
        if (const Node* items = schema.find("items"))
            for (const Node& item : value.items()) check(*items, item, d, depth + 1);
    }

    void checkCombinations(const Node& schema, const Node& value, Diagnostics& d, int depth) const {
        if (const Node* all = schema.find("allOf"))
            for (const Node& s : all->items()) check(s, value, d, depth + 1);
        if (const Node* cond = schema.find("if")) {
            Diagnostics probe;
            check(*cond, value, probe, depth + 1);
            if (const Node* branch = schema.find(probe.hasErrors() ? "else" : "then")) check(*branch, value, d, depth + 1);
        }
        for (const char* keyword : {"anyOf", "oneOf"}) {
            const Node* options = schema.find(keyword);
            if (!options) continue;
            std::size_t matches = 0, best = 0;
            std::vector<Diagnostics> results(options->size());
            std::vector<std::size_t> score(options->size());
            for (std::size_t i = 0; i < options->size(); ++i) {
                check(options->items()[i], value, results[i], depth + 1);
                if (!results[i].hasErrors()) ++matches;
                // An alternative of the value's own type explains more than one that wants another type.
                score[i] = results[i].size() + (typeFits(options->items()[i], value, depth) ? 0 : 1000);
                if (score[i] < score[best]) best = i;
            }
            // None fits: the alternative that came closest explains the problem best.
            if (matches == 0) d.append(results[best]);
            if (matches > 1 && std::string(keyword) == "oneOf") d.error(value.pos(), "the value fits more than one of the allowed forms");
        }
    }

    [[nodiscard]] bool typeFits(const Node& schema, const Node& value, int depth) const {
        if (!schema.isMap() || depth > 64) return true;
        if (const Node* ref = schema.find("$ref"))
            if (const Node* target = resolve(ref->text()); target && !typeFits(*target, value, depth + 1)) return false;
        Diagnostics probe;
        return checkType(schema, value, probe);
    }

    const Node& mRoot;
};

void checkKeywords(const Node& schema, Diagnostics& d) {
    if (!schema.isMap()) {
        if (!(schema.isScalar() && (schema.text() == "true" || schema.text() == "false")))
            d.error(schema.pos(), "a schema must be an object or true/false");
        return;
    }
    for (std::size_t i = 0; i < schema.size(); ++i) {
        const std::string& k = schema.keys()[i].text();
        const Node& v = schema.items()[i];
        if (kAnnotations.count(k) || startsWith(k, "x-")) continue;
        if (!kKeywords.count(k)) {
            d.error(schema.keys()[i].pos(), "schema keyword '" + k + "' is not supported by this validator");
            continue;
        }
        if (k == "properties" || k == "patternProperties" || k == "$defs") {
            for (const Node& sub : v.items()) checkKeywords(sub, d);
        } else if (k == "items" || k == "additionalProperties" || k == "if" || k == "then" || k == "else") {
            checkKeywords(v, d);
        } else if (k == "anyOf" || k == "oneOf" || k == "allOf") {
            for (const Node& sub : v.items()) checkKeywords(sub, d);
        }
    }
}

}  // namespace

Result<JsonSchema> JsonSchema::load(const std::string& path, const std::string& displayPath) {
    auto document = loadDocument(path, displayPath);
    if (!document) return std::move(document.diagnostics());
    return fromDocument(document.take());
}

Result<JsonSchema> JsonSchema::fromDocument(Node root) {
    Diagnostics d;
    checkKeywords(root, d);
    // Every $ref must land somewhere: a dangling one would accept anything.
    std::vector<const Node*> stack{&root};
    Validator probe(root);
    while (!stack.empty()) {
        const Node* n = stack.back();
        stack.pop_back();
        if (n->isMap())
            if (const Node* ref = n->find("$ref"); ref && !probe.resolve(ref->text())) d.error(ref->pos(), "unresolved $ref '" + ref->text() + "'");
        for (const Node& item : n->items()) stack.push_back(&item);
    }
    if (d.hasErrors()) return d;
    return JsonSchema(std::move(root));
}

void JsonSchema::validate(const Node& document, Diagnostics& d) const { Validator(mRoot).check(mRoot, document, d, 0); }

std::string schemaFileFor(const std::string& schemaDirectory, const std::string& schemaValue, int currentVersion) {
    const auto slash = schemaValue.find('/');
    if (slash == std::string::npos || slash == 0) return {};
    const std::string kind = schemaValue.substr(0, slash);
    const std::string version = schemaValue.substr(slash + 1);
    if (version.empty() || version.size() > 6 || version.find_first_not_of("0123456789") != std::string::npos) return {};
    const std::string name = std::stoi(version) == currentVersion ? kind + ".schema.json" : kind + ".v" + version + ".schema.json";
    return (std::filesystem::path(schemaDirectory) / name).string();
}

}  // namespace tessera::describe
