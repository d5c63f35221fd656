#include "world/import/npy.h"

#include <cctype>
#include <charconv>
#include <cstring>
#include <limits>

#include "common/fixed_text.h"
#include "common/input_error.h"
#include "common/read_file.h"

namespace povbench {

namespace {

// The header of a .npy file is a Python dict literal such as
// {'descr': '<i8', 'fortran_order': False, 'shape': (43, 2), }.
class NpyHeaderParser {
 public:
  NpyHeaderParser(std::string_view text, const std::string& file)
      : text_(text), file_(file) {}

  void Parse(std::string* descr, bool* fortran_order,
             std::vector<size_t>* shape) {
    bool have_descr = false, have_order = false, have_shape = false;
    Expect('{');
    while (!Peek('}')) {
      const std::string key = QuotedString();
      Expect(':');
      if (key == "descr") {
        *descr = QuotedString();
        have_descr = true;
      } else if (key == "fortran_order") {
        *fortran_order = Boolean();
        have_order = true;
      } else if (key == "shape") {
        *shape = Tuple();
        have_shape = true;
      } else {
        Fail("unknown key '" + key + "'");
      }
      if (!Peek('}')) {
        Expect(',');
      }
    }
    Expect('}');
    if (!have_descr || !have_order || !have_shape) {
      Fail("needs the keys descr, fortran_order and shape");
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& problem) const {
    throw InputError(file_, "header",
                     problem + " in " + std::string(Trim(text_)));
  }

  void SkipSpace() {
    while (at_ < text_.size() &&
           std::strchr(" \t\r\n", text_[at_]) != nullptr) {
      ++at_;
    }
  }

  bool Peek(char c) {
    SkipSpace();
    return at_ < text_.size() && text_[at_] == c;
  }

  void Expect(char c) {
    if (!Peek(c)) {
      Fail(std::string("expected '") + c + "'");
    }
    ++at_;
  }

  std::string QuotedString() {
    SkipSpace();
    if (at_ >= text_.size() || (text_[at_] != '\'' && text_[at_] != '"')) {
      Fail("expected a quoted string");
    }
    const char quote = text_[at_++];
    const size_t end = text_.find(quote, at_);
    if (end == std::string_view::npos) {
      Fail("unterminated string");
    }
    std::string s(text_.substr(at_, end - at_));
    at_ = end + 1;
    return s;
  }

  bool Boolean() {
    SkipSpace();
    for (const auto& [word, value] :
         {std::pair{"True", true}, std::pair{"False", false}}) {
      if (text_.substr(at_, std::strlen(word)) == word) {
        at_ += std::strlen(word);
        return value;
      }
    }
    Fail("expected True or False");
  }

  std::vector<size_t> Tuple() {
    std::vector<size_t> values;
    Expect('(');
    while (!Peek(')')) {
      size_t v = 0;
      const auto [ptr, ec] =
          std::from_chars(text_.data() + at_, text_.data() + text_.size(), v);
      if (ec != std::errc()) {
        Fail("expected a dimension");
      }
      at_ = static_cast<size_t>(ptr - text_.data());
      values.push_back(v);
      if (!Peek(')')) {
        Expect(',');
      }
    }
    Expect(')');
    return values;
  }

  std::string_view text_;
  std::string file_;
  size_t at_ = 0;
};

uint64_t LittleEndian(std::string_view bytes, size_t at, size_t width) {
  uint64_t v = 0;
  for (size_t k = 0; k < width; ++k) {
    v |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[at + k]))
         << (8 * k);
  }
  return v;
}

}  // namespace

namespace {

// Where the header starts and how long it is, by the format's version.
void HeaderExtent(std::string_view bytes, const std::string& file,
                  size_t* header_at, size_t* header_length) {
  static constexpr std::string_view kMagic("\x93NUMPY", 6);
  if (bytes.size() < 10 || bytes.substr(0, 6) != kMagic) {
    throw InputError(file, "magic", "not a numpy .npy file");
  }
  const int major = static_cast<unsigned char>(bytes[6]);
  *header_at = 10;
  *header_length = 0;
  if (major == 1) {
    *header_length = LittleEndian(bytes, 8, 2);
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) {
      throw InputError(file, "header", "the file ends inside the header");
    }
    *header_length = LittleEndian(bytes, 8, 4);
    *header_at = 12;
  } else {
    throw InputError(file, "version",
                     "unsupported .npy version " + std::to_string(major) +
                         " (known: 1, 2, 3)");
  }
  if (*header_length > bytes.size() - *header_at) {
    throw InputError(file, "header", "the file ends inside the header");
  }
}

}  // namespace

NpyArray ParseNpy(std::string_view bytes, const std::string& file) {
  size_t header_at = 0;
  size_t header_length = 0;
  HeaderExtent(bytes, file, &header_at, &header_length);
  std::string descr;
  bool fortran_order = false;
  NpyArray array;
  NpyHeaderParser(bytes.substr(header_at, header_length), file)
      .Parse(&descr, &fortran_order, &array.shape);
  if (fortran_order) {
    throw InputError(file, "header", "fortran_order True is not supported");
  }
  // descr: byte order, kind, item size; '|' (not applicable) for one byte.
  const bool sized =
      descr.size() == 3 && std::isdigit(static_cast<unsigned char>(descr[2]));
  const size_t width = sized ? static_cast<size_t>(descr[2] - '0') : 0;
  const bool known_width = width == 1 || width == 2 || width == 4 || width == 8;
  if (!known_width || (descr[1] != 'i' && descr[1] != 'u') ||
      !(descr[0] == '<' || (descr[0] == '|' && width == 1))) {
    throw InputError(file, "header",
                     "descr '" + descr +
                         "' is not supported (little-endian "
                         "integers: <i1 to <i8, <u1 to <u8)");
  }
  const bool is_signed = descr[1] == 'i';
  size_t count = 1;
  for (size_t d : array.shape) {
    if (d != 0 && count > std::numeric_limits<size_t>::max() / d) {
      throw InputError(file, "header", "the shape is too large");
    }
    count *= d;
  }
  const size_t data_at = header_at + header_length;
  const size_t available = bytes.size() - data_at;
  if (count > available / width || count * width != available) {
    throw InputError(file, "data",
                     "holds " + std::to_string(available) +
                         " bytes, the shape needs " + std::to_string(count) +
                         " values of " + std::to_string(width) + " bytes");
  }
  array.values.reserve(count);
  for (size_t k = 0; k < count; ++k) {
    const uint64_t raw = LittleEndian(bytes, data_at + k * width, width);
    int64_t value = 0;
    if (is_signed) {
      // Sign-extend from the item's width.
      const unsigned shift = static_cast<unsigned>(64 - 8 * width);
      value = static_cast<int64_t>(raw << shift) >> shift;
    } else {
      if (raw > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
        throw InputError(file, "data[" + std::to_string(k) + "]",
                         "value " + std::to_string(raw) + " is too large");
      }
      value = static_cast<int64_t>(raw);
    }
    array.values.push_back(value);
  }
  return array;
}

NpyArray ReadNpy(const std::string& file) {
  const std::string bytes = ReadRegularFile(file);
  return ParseNpy(bytes, file);
}

}  // namespace povbench
