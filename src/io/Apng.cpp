#include "llum/io/Apng.h"

#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"

#include <zlib.h>

#include <cstdint>
#include <string>

namespace llum {

namespace {

void be32(std::string& s, std::uint32_t v) {
    s += char(v >> 24);
    s += char(v >> 16);
    s += char(v >> 8);
    s += char(v);
}

void be16(std::string& s, std::uint16_t v) {
    s += char(v >> 8);
    s += char(v);
}

void chunk(std::string& png, const char* type, const std::string& data) {
    be32(png, std::uint32_t(data.size()));
    const std::string body = std::string(type, 4) + data;
    png += body;
    be32(png,
         std::uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

// Filter type 0 (none) on every row, then zlib.
std::string compressed(const Image& im) {
    std::string raw;
    raw.reserve(std::size_t(im.height) * (im.width * 4 + 1));
    for (int y = 0; y < im.height; ++y) {
        raw += '\0';
        raw.append(reinterpret_cast<const char*>(&im.pixels[std::size_t(y) * im.width * 4]),
                   std::size_t(im.width) * 4);
    }
    uLongf size = compressBound(uLong(raw.size()));
    std::string out(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                  reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 9) != Z_OK)
        throw IoError("writeApng(): zlib failed");
    out.resize(size);
    return out;
}

} // namespace

void writeApng(const std::vector<Image>& frames, const std::filesystem::path& path, int delayMs) {
    if (frames.empty())
        throw Error("writeApng(): no frames");
    const int w = frames[0].width, h = frames[0].height;
    std::string png("\x89PNG\r\n\x1a\n", 8);
    std::string ihdr;
    be32(ihdr, std::uint32_t(w));
    be32(ihdr, std::uint32_t(h));
    ihdr += std::string("\x08\x06\x00\x00\x00", 5); // 8-bit RGBA, no interlace
    chunk(png, "IHDR", ihdr);
    std::string actl;
    be32(actl, std::uint32_t(frames.size()));
    be32(actl, 0); // loop forever
    chunk(png, "acTL", actl);
    std::uint32_t sequence = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        if (frames[i].width != w || frames[i].height != h)
            throw Error("writeApng(): frames differ in size");
        std::string fctl;
        be32(fctl, sequence++);
        be32(fctl, std::uint32_t(w));
        be32(fctl, std::uint32_t(h));
        be32(fctl, 0);
        be32(fctl, 0);
        be16(fctl, std::uint16_t(delayMs));
        be16(fctl, 1000);
        fctl += std::string("\x00\x00", 2); // dispose none, blend source
        chunk(png, "fcTL", fctl);
        const std::string data = compressed(frames[i]);
        if (i == 0) {
            chunk(png, "IDAT", data); // the first frame is also the still image
        } else {
            std::string fdat;
            be32(fdat, sequence++);
            chunk(png, "fdAT", fdat + data);
        }
    }
    chunk(png, "IEND", "");
    writeFileAtomically(path, png);
}

} // namespace llum
