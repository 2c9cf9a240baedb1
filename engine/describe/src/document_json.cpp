// JSON through nlohmann-json's SAX interface. nlohmann reports no positions for values, so the input
// iterator counts what the lexer consumed, and each event's start is found by skipping the separators
// (whitespace, ',' and ':') that JSON allows between the previous token and this one.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <iterator>
#include <set>

#include "tessera/describe/document.hpp"

namespace tessera::describe {

namespace {

class CountingIterator {
public:
    using iterator_category = std::input_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    CountingIterator(const char* at, const char* base, std::size_t* consumed) : mAt(at), mBase(base), mConsumed(consumed) {}
    reference operator*() const { return *mAt; }
    CountingIterator& operator++() {
        ++mAt;
        *mConsumed = static_cast<std::size_t>(mAt - mBase);
        return *this;
    }
    CountingIterator operator++(int) {
        CountingIterator old = *this;
        ++*this;
        return old;
    }
    bool operator==(const CountingIterator& other) const { return mAt == other.mAt; }
    bool operator!=(const CountingIterator& other) const { return mAt != other.mAt; }

private:
    const char* mAt;
    const char* mBase;
    std::size_t* mConsumed;
};

class Builder : public nlohmann::json_sax<nlohmann::json> {
public:
    Builder(const std::string& path, std::string_view text, const std::size_t& consumed)
        : mPath(path), mText(text), mConsumed(consumed) {
        mLineStarts.push_back(0);
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') mLineStarts.push_back(i + 1);
    }

    bool null() override { return value(Node::null(start())); }
    bool boolean(bool v) override { return value(Node::scalar(v ? "true" : "false", start())); }
    bool number_integer(number_integer_t v) override { return value(Node::scalar(std::to_string(v), start())); }
    bool number_unsigned(number_unsigned_t v) override { return value(Node::scalar(std::to_string(v), start())); }
    bool number_float(number_float_t, const string_t& raw) override { return value(Node::scalar(raw, start())); }
    bool string(string_t& v) override { return value(Node::scalar(v, start(), true)); }
    bool binary(binary_t&) override { return value(Node::null(start())); }
    bool start_object(std::size_t) override { return open(Node::map(start())); }
    bool start_array(std::size_t) override { return open(Node::sequence(start())); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& k) override {
        const SourcePos pos = start();
        Frame& top = mStack.back();
        if (!top.seen.insert(k).second) mDiagnostics.error(pos, "duplicate key '" + k + "'");
        top.pendingKey = Node::scalar(k, pos, true);
        return true;
    }

    bool parse_error(std::size_t offset, const std::string&, const nlohmann::detail::exception& e) override {
        std::string message = e.what();
        // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..." -> "syntax error ..."
        if (const auto colon = message.find(": "); colon != std::string::npos) message = message.substr(colon + 2);
        mDiagnostics.error(at(tokenStart(offset > 0 ? offset - 1 : 0, message)), "JSON " + message);
        return false;
    }

    Node takeRoot() { return std::move(mRoot); }
    Diagnostics& diagnostics() { return mDiagnostics; }

private:
    struct Frame {
        Node node;
        Node pendingKey;
        std::set<std::string> seen;
    };

    SourcePos at(std::size_t offset) const {
        // The last line start at or before the offset (a binary search: documents may have millions of lines).
        const auto next = std::upper_bound(mLineStarts.begin(), mLineStarts.end(), offset);
        const auto line = static_cast<std::size_t>(std::distance(mLineStarts.begin(), next)) - 1;
        return {mPath, static_cast<int>(line) + 1, static_cast<int>(offset - mLineStarts[line]) + 1};
    }

    // nlohmann's offset is just past the last character read. For "... - unexpected <token>" that is the end
    // of a complete token; point at its start instead (a string's opening quote, a number's first digit).
    std::size_t tokenStart(std::size_t last, const std::string& message) const {
        const auto dash = message.find(" - ");
        if (dash == std::string::npos || message.compare(dash, 14, " - unexpected ") != 0 || last >= mText.size()) return last;
        if (mText[last] == '"') {
            for (std::size_t i = last; i-- > 0;) {
                std::size_t backslashes = 0;
                while (backslashes < i && mText[i - 1 - backslashes] == '\\') ++backslashes;
                if (mText[i] == '"' && backslashes % 2 == 0) return i;
            }
            return last;
        }
        auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+'; };
        std::size_t first = last;
        while (first > 0 && word(mText[last]) && word(mText[first - 1])) --first;
        return first;
    }

    SourcePos start() {
        std::size_t i = mLastEnd;
        while (i < mText.size() && (mText[i] == ' ' || mText[i] == '\t' || mText[i] == '\r' || mText[i] == '\n' ||
                                    mText[i] == ',' || mText[i] == ':'))
            ++i;
        mLastEnd = mConsumed;
        return at(i);
    }

    bool value(Node node) {
        if (mStack.empty()) {
            mRoot = std::move(node);
        } else if (mStack.back().node.isMap()) {
            Frame& top = mStack.back();
            top.node.insert(std::move(top.pendingKey), std::move(node));
        } else {
            mStack.back().node.push(std::move(node));
        }
        return true;
    }

    bool open(Node node) {
        mStack.push_back(Frame{std::move(node), {}, {}});
        return true;
    }

    bool close() {
        mLastEnd = mConsumed;
        Node done = std::move(mStack.back().node);
        mStack.pop_back();
        return value(std::move(done));
    }

    const std::string& mPath;
    std::string_view mText;
    const std::size_t& mConsumed;
    std::size_t mLastEnd = 0;
    std::vector<std::size_t> mLineStarts;
    std::vector<Frame> mStack;
    Node mRoot;
    Diagnostics mDiagnostics;
};

}  // namespace

Result<Node> parseJson(const std::string& path, std::string_view text) {
    std::size_t consumed = 0;
    Builder builder(path, text, consumed);
    const char* base = text.data();
    CountingIterator first(base, base, &consumed), last(base + text.size(), base, &consumed);
    const bool ok = nlohmann::json::sax_parse(first, last, &builder);
    if (!ok || builder.diagnostics().hasErrors()) {
        if (!builder.diagnostics().hasErrors()) builder.diagnostics().error({path, 1, 1}, "JSON parse failed");
        return std::move(builder.diagnostics());
    }
    return builder.takeRoot();
}

}  // namespace tessera::describe
