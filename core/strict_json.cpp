#include "core/strict_json.h"

#include <algorithm>
#include <cctype>
#include <vector>

#include "core/error.h"
#include "core/printable.h"

namespace fsot {
namespace {

using json = nlohmann::json;

// Line and column (both from 1) of a byte offset, for messages.
std::string place(const std::string& text, std::size_t byte) {
    if (byte > text.size()) byte = text.size();
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < byte; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Printable, short form of the token the parser stopped at.
std::string shown(const std::string& token) { return printable(token, 24); }

// Builds the document like nlohmann's own DOM reader, remembering where it is (for messages)
// and refusing what that reader lets through.
class StrictBuilder : public nlohmann::json_sax<json> {
  public:
    StrictBuilder(const std::string& text, const std::string& origin)
        : text_(text), origin_(origin) {}

    json take() { return std::move(root_); }

    bool null() override { return add(nullptr); }
    bool boolean(bool v) override { return add(v); }
    bool number_integer(number_integer_t v) override { return add(v); }
    bool number_unsigned(number_unsigned_t v) override { return add(v); }
    bool number_float(number_float_t v, const string_t&) override { return add(v); }
    bool string(string_t& v) override { return add(std::move(v)); }
    bool binary(binary_t& v) override { return add(json::binary(std::move(v))); }

    bool start_object(std::size_t) override { return open(json::object(), false); }
    bool key(string_t& k) override {
        Frame& f = frames_.back();
        if (f.value->contains(k)) fail_at_key(k, "duplicate key");
        f.key = k;
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(json::array(), true); }
    bool end_array() override { return close(); }

    bool parse_error(std::size_t position, const std::string& last_token,
                     const nlohmann::detail::exception& ex) override {
        // `position` counts the bytes read, the offending one included.
        if (ex.id == 406) {  // out_of_range.406: a number beyond a double's range
            const std::size_t start =
                position >= last_token.size() ? position - last_token.size() : 0;
            throw Error(origin_ + ": " + where() + ": number " + shown(last_token) +
                        " is out of range (a double reaches about 1.8e308) (" +
                        place(text_, start) + ")");
        }
        const std::size_t at = std::min(position == 0 ? 0 : position - 1, text_.size());
        if (at >= text_.size())
            throw Error(origin_ + ": not valid JSON: unexpected end of file" + context() + " (" +
                        place(text_, at) + ")");
        if (complete_)
            throw Error(origin_ +
                        ": trailing data after the JSON document (one object per file) (" +
                        place(text_, at) + ")");
        if (!last_token.empty() && last_token[0] == '"') {
            std::size_t start = at;
            while (start > 0 && text_[start] != '"') --start;
            throw Error(origin_ + ": not valid JSON: bad string " +
                        shown(text_.substr(start, at + 1 - start)) +
                        " (control characters must be escaped, text must be UTF-8)" + context() +
                        " (" + place(text_, start) + ")");
        }
        // the word the reader stopped in ("tru}", "12x", "not"), or the single bad character
        auto word = [&](std::size_t i) {
            return std::isalnum(static_cast<unsigned char>(text_[i])) || text_[i] == '.' ||
                   text_[i] == '-' || text_[i] == '+';
        };
        std::size_t start = at, end = at + 1;
        while (start > 0 && word(start - 1)) --start;
        while (end < text_.size() && word(end) && word(at)) ++end;
        throw Error(origin_ + ": not valid JSON: unexpected '" +
                    shown(text_.substr(start, end - start)) + "'" + context() + " (" +
                    place(text_, start) + ")");
    }

  private:
    struct Frame {
        json* value;
        bool array;
        std::string key;
    };

    // The key path of the value being read ("classes[1].weight"), or "(top level)".
    std::string where() const {
        std::string path;
        for (std::size_t k = 0; k < frames_.size(); ++k) {
            const Frame& f = frames_[k];
            if (f.array) {
                // the element being read: the last one placed while it is open, else the next one
                const std::size_t index = f.value->size() - (k + 1 < frames_.size() ? 1 : 0);
                path += "[" + std::to_string(index) + "]";
            } else if (!f.key.empty()) {
                path += (path.empty() ? "" : ".") + f.key;
            }
        }
        return path.empty() ? "(top level)" : path;
    }
    std::string context() const {
        std::string w = where();
        return w == "(top level)" ? "" : " in " + w;
    }

    [[noreturn]] void fail_at_key(const std::string& k, const std::string& what) const {
        std::string path = where();
        path = path == "(top level)" ? k : path + "." + k;
        throw Error(origin_ + ": " + path + ": " + what);
    }

    // Places a value where the reader is and returns it.
    json* place_value(json&& v) {
        if (frames_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& f = frames_.back();
        if (f.array) {
            f.value->push_back(std::move(v));
            return &f.value->back();
        }
        json* slot = &(*f.value)[f.key];
        *slot = std::move(v);
        return slot;
    }
    bool add(json&& v) {
        place_value(std::move(v));
        if (frames_.empty())
            complete_ = true;
        else if (!frames_.back().array)
            frames_.back().key.clear();
        return true;
    }
    bool open(json&& container, bool array) {
        if (static_cast<int>(frames_.size()) >= kMaxJsonDepth)
            throw Error(origin_ + ": " + where() + ": nested deeper than " +
                        std::to_string(kMaxJsonDepth) + " levels");
        json* v = place_value(std::move(container));
        frames_.push_back({v, array, ""});
        return true;
    }
    bool close() {
        frames_.pop_back();
        if (!frames_.empty() && !frames_.back().array) frames_.back().key.clear();
        if (frames_.empty()) complete_ = true;
        return true;
    }

    const std::string& text_;
    const std::string& origin_;
    json root_;
    std::vector<Frame> frames_;
    bool complete_ = false;
};

}  // namespace

json parse_strict_json(const std::string& text, const std::string& origin) {
    StrictBuilder builder(text, origin);
    if (!json::sax_parse(text, &builder, json::input_format_t::json, true))
        throw Error(origin + ": not valid JSON");  // parse_error() throws first; kept for safety
    return builder.take();
}

}  // namespace fsot
