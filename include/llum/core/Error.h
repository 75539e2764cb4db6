#pragma once

#include <stdexcept>
#include <string>

namespace llum {

/// Base of every recoverable failure llum reports. The message is one line that
/// says what went wrong and where (a file, a key path, a line and column).
class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The command line was wrong (exit status 2 in the CLI).
class UsageError : public Error {
  public:
    using Error::Error;
};

/// A scene file or model file could not be read or is malformed.
class ParseError : public Error {
  public:
    using Error::Error;
};

/// A file could not be opened, read or written.
class IoError : public Error {
  public:
    using Error::Error;
};

/// An OpenGL or EGL failure: no context, a shader that does not compile, ...
class GlError : public Error {
  public:
    using Error::Error;
};

} // namespace llum
