// The document layer: YAML and JSON syntax errors and duplicate keys, with 1-based positions.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "descriptor_test_support.hpp"
#include "tessera/describe/document.hpp"

namespace tessera::describe {
namespace {

using test::document;
using test::failureOf;
using test::firstError;

TEST(DocumentYaml, PositionsAreOneBased) {
    const Node root = document("a.yaml", "schema: effect/1\nstages:\n  vertex: a.vert\nstate: {cull: back}\n");
    ASSERT_TRUE(root.isMap());
    ASSERT_EQ(root.keys().size(), 3u);
    EXPECT_EQ(root.keys()[1].pos().str(), "a.yaml:2:1");
    const Node* stages = root.find("stages");
    ASSERT_NE(stages, nullptr);
    EXPECT_EQ(stages->keys()[0].pos().str(), "a.yaml:3:3");
    EXPECT_EQ(stages->items()[0].pos().str(), "a.yaml:3:11");
    EXPECT_EQ(stages->items()[0].text(), "a.vert");
    const Node* state = root.find("state");
    ASSERT_NE(state, nullptr);
    EXPECT_EQ(state->pos().str(), "a.yaml:4:8");  // the flow map's '{'
    EXPECT_EQ(state->items()[0].pos().str(), "a.yaml:4:15");
}

TEST(DocumentYaml, QuotedScalarsAreMarked) {
    const Node root = document("a.yaml", "a: 1\nb: '1'\nc: \"1\"\n");
    EXPECT_FALSE(root.find("a")->quoted());
    EXPECT_TRUE(root.find("b")->quoted());
    EXPECT_TRUE(root.find("c")->quoted());
}

TEST(DocumentYaml, SyntaxErrorNamesYamlCppPositionPlusOne) {
    // yaml-cpp marks the second ':' at 0-based (0, 4).
    const auto d = failureOf(parseDocument("bad.yaml", "a: b: c\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "bad.yaml:1:5: error: unexpected ':' here (check the indentation above, or quote a value that contains ': ')\n    a: b: c\n        ^");
}

// Issue #38 defect 8: a missing ']' was reported where the reader gave up, lines later, without the line. Now at the
// bracket that was opened, with its line and a caret (as the GLSL path shows its errors).
TEST(DocumentYaml, AnUnclosedBracketIsReportedWhereItOpensWithItsLine) {
    auto d = failureOf(parseDocument("bad.yaml", "schema: effect/1\nstages: [a, b\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "bad.yaml:2:9: error: this '[' list is not closed with ']' (the reader gave up at 3:1)\n    stages: [a, b\n            ^");
    d = failureOf(parseDocument("m.material.yaml", "schema: material/1\neffect: e.yaml\nparameters:\n  roughness: 0.5  # [not this one]\n"
                                                   "  albedo: {r: '[', g: [0.2, 0.1]\n  metallic: 0.0\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items().front().pos.line, 5);
    EXPECT_EQ(d.items().front().pos.column, 11) << "the '{', past the quoted '[' and the closed list";
    EXPECT_NE(firstError(d).find("this '{' mapping is not closed with '}'"), std::string::npos) << firstError(d);
}

TEST(DocumentYaml, BadIndentation) {
    const auto d = failureOf(parseDocument("bad.yaml", "schema: effect/1\nstages:\n  vertex: a\n fragment: b\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "bad.yaml:4:2: error: this line's indentation matches no mapping above it (indent it as its siblings are)\n     fragment: b\n     ^");
}

// yaml-cpp's own words for these were "unknown escape character", "illegal map value" and "bad file".
TEST(DocumentYaml, BytesAndLimitsYamlCppMisreportsGetMessagesOfTheirOwn) {
    auto d = failureOf(parseDocument("nul.yaml", std::string("schema: effect/1\nname: \"a\0b\"\n", 28)));
    EXPECT_EQ(firstError(d), "nul.yaml:2:9: error: the file contains a NUL byte here (binary data, or saved as UTF-16?)");
    d = failureOf(parseDocument("cr.yaml", "schema: effect/1\rstages: {}\r"));
    EXPECT_EQ(firstError(d), "cr.yaml:1:17: error: this line ends with a lone carriage return (classic Mac line endings); save the file with LF or CRLF");
    d = failureOf(parseDocument("escape.yaml", "a: \"x\\qy\"\n"));
    EXPECT_NE(firstError(d).find("unknown escape '\\q' in a double-quoted string (use single quotes to keep backslashes)"), std::string::npos) << firstError(d);
    d = failureOf(parseDocument("deep.yaml", "a: " + std::string(3000, '[') + std::string(3000, ']') + "\n"));
    EXPECT_NE(firstError(d).find("gave up on the document (it nests too deeply, or is not text)"), std::string::npos) << firstError(d);
    ASSERT_TRUE(parseDocument("crlf.yaml", "a: 1\r\nb: 2\r\n").ok()) << "CRLF stays fine";
}

TEST(DocumentYaml, DuplicateKeyPointsAtTheSecondOne) {
    const auto d = failureOf(parseDocument("dup.yaml", "schema: effect/1\nstages:\n  vertex: a\n  vertex: b\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "dup.yaml:4:3: error: duplicate key 'vertex'\n      vertex: b\n      ^");
}

TEST(DocumentYaml, AllDuplicateKeysAreReported) {
    const auto d = failureOf(parseDocument("dup.yaml", "a: 1\nb: 2\na: 3\nc: {x: 1, x: 2}\nb: 4\n"));
    ASSERT_EQ(d.size(), 3u);
    EXPECT_EQ(d.items()[0].str(), "dup.yaml:3:1: error: duplicate key 'a'\n    a: 3\n    ^");
    EXPECT_EQ(d.items()[1].str(), "dup.yaml:4:11: error: duplicate key 'x'\n    c: {x: 1, x: 2}\n              ^");
    EXPECT_EQ(d.items()[2].str(), "dup.yaml:5:1: error: duplicate key 'b'\n    b: 4\n    ^");
}

TEST(DocumentJson, ChosenByExtension) {
    // The same text is a JSON object and a YAML flow map; only JSON rejects the comment.
    const std::string text = "{\"a\": 1} # note\n";
    EXPECT_TRUE(parseDocument("x.yaml", text).ok());
    EXPECT_FALSE(parseDocument("x.json", text).ok());
}

TEST(DocumentJson, TrailingCommaIsASyntaxErrorAtTheBrace) {
    const auto d = failureOf(parseDocument("bad.json", "{\n  \"schema\": \"effect/1\",\n}\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d),
              "bad.json:3:1: error: JSON syntax error while parsing object key - unexpected '}'; expected string literal\n    }\n    ^");
}

TEST(DocumentJson, MissingColonIsReportedAtTheValue) {
    const auto d = failureOf(parseDocument("bad.json", "{\"schema\" \"effect/1\"}"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].pos.line, 1);
    EXPECT_EQ(d.items()[0].pos.column, 11);
    EXPECT_EQ(d.items()[0].message,
              "JSON syntax error while parsing object separator - unexpected string literal; expected ':'");
}

TEST(DocumentJson, UnexpectedNumberIsReportedAtItsFirstDigit) {
    const auto d = failureOf(parseDocument("bad.json", "{\"a\": [1 -25.5e1]}"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].pos.str(), "bad.json:1:10");
    EXPECT_EQ(d.items()[0].message, "JSON syntax error while parsing array - unexpected number literal; expected ']'");
}

TEST(DocumentJson, UnexpectedStringWithEscapedQuotesIsReportedAtItsOpeningQuote) {
    const auto d = failureOf(parseDocument("bad.json", "[\"a\" \"say \\\"hi\\\" \\\\\"]"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].pos.str(), "bad.json:1:6");
}

TEST(DocumentJson, MissingCommaIsReportedAtTheNextKey) {
    const auto d = failureOf(parseDocument("bad.json", "{\n  \"a\": 1\n  \"b\": 2\n}\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].pos.str(), "bad.json:3:3");
    EXPECT_EQ(d.items()[0].message, "JSON syntax error while parsing object - unexpected string literal; expected '}'");
}

TEST(DocumentJson, InvalidLiteral) {
    const auto d = failureOf(parseDocument("bad.json", "{\"a\": [1, tru]}"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].pos.str(), "bad.json:1:14");  // the ']' that ends the broken literal
    // nlohmann's "last read" text also holds what came before the literal; only its start is ours to check.
    EXPECT_EQ(d.items()[0].message.rfind("JSON syntax error while parsing value - invalid literal; last read: '", 0), 0u)
        << d.items()[0].message;
}

TEST(DocumentJson, UnexpectedEndOfInput) {
    const auto d = failureOf(parseDocument("bad.json", "{\"a\": [1, 2]\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].pos.str(), "bad.json:2:1");
    EXPECT_EQ(d.items()[0].message, "JSON syntax error while parsing object - unexpected end of input; expected '}'");
}

TEST(DocumentJson, DuplicateKeyPointsAtTheSecondOne) {
    const auto d = failureOf(parseDocument("dup.json", "{\n  \"stages\": {\n    \"vertex\": \"a\",\n    \"vertex\": \"b\"\n  }\n}\n"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "dup.json:4:5: error: duplicate key 'vertex'\n        \"vertex\": \"b\"\n        ^");
}

TEST(DocumentJson, SameKeyInDifferentObjectsIsNoDuplicate) {
    const Node root = document("ok.json", "{\"a\": {\"x\": 1}, \"b\": {\"x\": 2}, \"x\": 3}");
    ASSERT_TRUE(root.isMap());
    EXPECT_EQ(root.find("a")->find("x")->text(), "1");
    EXPECT_EQ(root.find("b")->find("x")->text(), "2");
    EXPECT_EQ(root.find("x")->text(), "3");
}

TEST(DocumentJson, ValuesKeepTheirKindAndText) {
    const Node root = document("v.json", R"({"s": "text", "i": -3, "f": 2.50, "b": true, "n": null, "l": [1, "2"]})");
    EXPECT_TRUE(root.find("s")->quoted());
    EXPECT_EQ(root.find("s")->text(), "text");
    EXPECT_FALSE(root.find("i")->quoted());
    EXPECT_EQ(root.find("i")->text(), "-3");
    EXPECT_EQ(root.find("f")->text(), "2.50");  // the raw number text, as YAML would keep it
    EXPECT_EQ(root.find("b")->text(), "true");
    EXPECT_TRUE(root.find("n")->isNull());
    ASSERT_TRUE(root.find("l")->isSequence());
    ASSERT_EQ(root.find("l")->size(), 2u);
    EXPECT_FALSE(root.find("l")->items()[0].quoted());
    EXPECT_TRUE(root.find("l")->items()[1].quoted());
}

TEST(Document, MissingFileIsADiagnosticNamingIt) {
    const auto d = failureOf(loadDocument("/nonexistent/tessera/x.effect.yaml", "data/effects/x.effect.yaml"));
    EXPECT_EQ(firstError(d), "data/effects/x.effect.yaml: error: cannot read this descriptor: it does not exist");
}

// Hostile documents (issue #20): each is a clean, positioned error in bounded time and memory.
TEST(DocumentHostile, AnAliasInsideItsOwnAnchorIsAnErrorNotACrash) {
    for (const char* text : {"description: &a [*a]\n", "x: &a {y: *a}\n", "a: &a [1, [2, *a]]\n"}) {
        const auto d = failureOf(parseDocument("cycle.yaml", text));
        EXPECT_NE(firstError(d).find("a YAML alias refers to a node that contains it"), std::string::npos) << text << ": " << d.str();
    }
    // An alias to a sibling is fine (not a cycle).
    const auto fine = parseDocument("ok.yaml", "a: &x [1, 2]\nb: *x\n");
    ASSERT_TRUE(fine) << fine.diagnostics().str();
    EXPECT_EQ(fine->find("b")->size(), 2u);
}

TEST(DocumentHostile, BillionLaughsStopsAtTheValueLimit) {
    // Nine levels of ten aliases each would expand to 10^9 values.
    std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int level = 1; level <= 9; ++level) {
        const std::string previous = "*l" + std::to_string(level - 1);
        text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
        for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + previous;
        text += "]\n";
    }
    const auto d = failureOf(parseDocument("laughs.yaml", text));
    EXPECT_NE(firstError(d).find("the document expands to more than 1000000 values"), std::string::npos) << d.str();
}

// A large file that names a map by alias on every line (as generated scenes of 100 000 objects do) expands to
// more than a million values but fewer than it has bytes: it loads. The limit grows with the file, not with
// what its aliases multiply.
TEST(DocumentHostile, ALargeFileOfAliasesLoadsWithinItsSize) {
    std::string text = "items:\n  - {mesh: &m {type: sphere, radius: 0.6, segments: 16, rings: 8}, at: [0, 0, 0]}\n";
    for (int i = 1; i < 110000; ++i) text += "  - {mesh: *m, at: [" + std::to_string(i) + ", 0.7, 1]}\n";
    const auto doc = parseDocument("many.yaml", text);
    ASSERT_TRUE(doc) << doc.diagnostics().str();
    EXPECT_EQ(doc->find("items")->size(), 110000u);  // 1.1 million values in 3.6 MB
}

TEST(DocumentHostile, JsonPositionsStayRightInAMillionLineFile) {
    std::string text = "[\n";
    for (int i = 0; i < 1'000'000; ++i) text += i ? ",\n 1" : " 1";
    text += "\n]\n";
    const auto root = parseDocument("long.json", text);
    ASSERT_TRUE(root) << root.diagnostics().str();
    ASSERT_EQ(root->size(), 1'000'000u);
    EXPECT_EQ(root->items().back().pos().str(), "long.json:1000001:2");
}

TEST(DocumentHostile, OnlyRegularFilesOfBoundedSizeAreRead) {
    const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "tessera_document_hostile";
    std::filesystem::create_directories(folder);
    // A FIFO would block a plain open forever; it is refused before opening.
    const std::string fifo = (folder / "pipe.material.yaml").string();
    std::filesystem::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_EQ(firstError(failureOf(loadDocument(fifo, "pipe.material.yaml"))),
              "pipe.material.yaml: error: cannot read this descriptor: it is a FIFO, not a regular file");
    // /dev/zero never ends.
    EXPECT_EQ(firstError(failureOf(loadDocument("/dev/zero", "zero.material.yaml"))),
              "zero.material.yaml: error: cannot read this descriptor: it is a device, not a regular file");
    // A directory.
    EXPECT_EQ(firstError(failureOf(loadDocument(folder.string(), "folder.material.yaml"))),
              "folder.material.yaml: error: cannot read this descriptor: it is a directory, not a file");
    // 17 MiB (sparse: its size is what is checked, before any byte is read).
    const std::string big = (folder / "big.scene.yaml").string();
    { std::ofstream create(big); }
    std::filesystem::resize_file(big, 17u << 20);
    EXPECT_EQ(firstError(failureOf(loadDocument(big, "big.scene.yaml"))),
              "big.scene.yaml: error: cannot read this descriptor: it is 17 MiB, over the 16 MiB limit for this kind of file");
}

}  // namespace
}  // namespace tessera::describe
