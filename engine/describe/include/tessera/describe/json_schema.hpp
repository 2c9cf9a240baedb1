#pragma once
// A JSON Schema (draft 2020-12) validator for the subset the published schemas in schemas/ use, over the
// engine's own document model: YAML and JSON files are checked the same way and every problem comes back
// at the line and column of the value, like the loaders' diagnostics.
//
// Supported: type (string or list), enum, const, properties, required, additionalProperties (bool or
// schema), patternProperties, items, minItems, maxItems, minimum, maximum, exclusiveMinimum,
// exclusiveMaximum, pattern, anyOf, oneOf, allOf, if/then/else, $ref to "#" or "#/$defs/NAME". Annotations
// ($schema, $id, $comment, title, description, markdownDescription, default, examples) are ignored.
// Any other keyword is an error when the schema is loaded, so the subset never silently grows a hole.
//
// YAML scalars carry no type of their own: a plain scalar is a number, integer or boolean when the loaders
// would read it as one (readNumber, readInt, readBool); a quoted scalar is always a string.
#include <string>

#include "tessera/describe/document.hpp"

namespace tessera::describe {

class JsonSchema {
public:
    [[nodiscard]] static Result<JsonSchema> load(const std::string& path, const std::string& displayPath = {});
    [[nodiscard]] static Result<JsonSchema> fromDocument(Node root);

    // Every violation in `document`, as errors at the offending value (a missing key: at its mapping; an
    // unknown key: at the key).
    void validate(const Node& document, Diagnostics& d) const;
    [[nodiscard]] const Node& root() const { return mRoot; }

private:
    explicit JsonSchema(Node root) : mRoot(std::move(root)) {}
    Node mRoot;
};

// The schema file for a descriptor: "effect/1" -> <dir>/effect.schema.json, an older version N ->
// <dir>/effect.vN.schema.json. Empty when the text is not KIND/N.
[[nodiscard]] std::string schemaFileFor(const std::string& schemaDirectory, const std::string& schemaValue, int currentVersion);

}  // namespace tessera::describe
