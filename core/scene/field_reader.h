// Reads the fields of one element line from its tokens, in order: positions, directions,
// numbers in a range, colours and the object options. Every error names the element and field,
// e.g. "sphere diameter: expected ..., found '0'"; messages are built only on failure.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "scene/line_tokenizer.h"
#include "scene/number_grammar.h"
#include "scene/parameters.h"
#include "scene/parser.h"
#include "scene/scene.h"

namespace rt::parsing {

// A token as messages quote it: in single quotes, cut after 40 characters.
std::string quoted(std::string_view text);

// Names the place of an error: "centre" or "centre x", after the element's own name.
struct Field {
    const char* name = nullptr;
    const char* part = nullptr;  // vector component or colour channel
};

class FieldReader {
public:
    // `tokens` holds the line's tokens, token 0 the identifier; `element` names it in messages.
    FieldReader(const std::string& file, int line, const std::vector<Token>& tokens, int end_column,
                const char* element)
        : file_(file), line_(line), tokens_(tokens), end_column_(end_column), element_(element) {}

    // Inline, like number_grammar.h's readers: the usual field costs no call of its own.
    Vec3 position(const char* field) {
        return vector_of(next({field}, "x,y,z"), field, param::coordinate.hard);
    }
    Vec3 direction(const char* field);  // of unit length
    double number(const char* field, const Range& range) {
        return number_of(next({field}, range.text), {field}, range);
    }
    Color8 colour(const char* field) { return colour_of(next({field}, "a colour R,G,B"), field); }

    // A, C and L take nothing after their fields.
    void expect_end() const;

    // Object options after the colour: checker:R,G,B and bump:PATH, each at most once. A bump
    // path is added to `bumps` with its place.
    ObjectOptions options(std::vector<BumpReference>& bumps);

private:
    const Token& next(Field field, const char* expected) {
        if (index_ >= tokens_.size()) fail_at_end(field, expected);
        return tokens_[index_++];
    }

    // The usual field in one pass, else part by part to say which part is wrong and how.
    Vec3 vector_of(const Token& token, const char* field, const Range& range) const {
        Vec3 v;
        if (read_triple(token.text, range, v)) return v;
        return vector_by_parts(token, field, range);
    }
    Color8 colour_of(const Token& token, const char* field) const {
        Color8 colour;
        if (read_colour(token.text, colour)) return colour;
        return colour_by_parts(token, field);
    }

    [[noreturn]] void fail(int column, Field field, const std::string& message) const;
    [[noreturn]] void fail_at_end(Field field, const char* expected) const;
    std::array<Token, 3> components(const Token& token, const char* field, const char* shape) const;
    Vec3 vector_by_parts(const Token& token, const char* field, const Range& range) const;
    double number_of(const Token& token, Field field, const Range& range) const;
    Color8 colour_by_parts(const Token& token, const char* field) const;
    int component_of(const Token& token, Field field) const;

    const std::string& file_;
    int line_;
    const std::vector<Token>& tokens_;
    int end_column_;
    const char* element_;
    std::size_t index_ = 1;  // token 0 is the identifier
};

}  // namespace rt::parsing
