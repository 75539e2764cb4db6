// Moodle's grading worksheet read field by field, keeping each field's bytes, so that what
// llum writes back differs from the download in the grade and feedback fields only.
#include "MoodleWorksheet.h"

#include "CheckInternal.h"

#include "llum/core/Error.h"
#include "llum/io/AtomicFile.h"

#include <algorithm>
#include <cctype>

namespace llum::check {

WorksheetColumns parseWorksheetColumns(const std::string& text) {
    std::vector<std::string> parts;
    std::string part;
    for (std::size_t i = 0; i <= text.size(); ++i) {
        if (i == text.size() || text[i] == ',') {
            parts.push_back(part);
            part.clear();
        } else {
            part += text[i];
        }
    }
    if (parts.size() != 3 || parts[0].empty() || parts[1].empty() || parts[2].empty())
        throw UsageError("--moodle-columns: expected three header names, IDENTIFIER,GRADE,FEEDBACK "
                         "(as in the worksheet's first line), got " +
                         printable(text, false));
    return {parts[0], parts[1], parts[2], true};
}

const std::vector<std::string>& localisedHeaders(const std::string& role) {
    // Moodle's language packs: the assignment's "recordid", the gradebook's "grade" and the
    // feedback comments plugin's name (Spanish Moodle has had both "retroalimentación" and
    // "retroacción").
    static const std::vector<std::string> identifier{"Identifier", "Identificador"};
    static const std::vector<std::string> grade{"Grade", "Qualificació", "Calificación"};
    static const std::vector<std::string> feedback{"Feedback comments", "Comentaris de retroacció",
                                                   "Comentarios de retroalimentación",
                                                   "Comentarios de retroacción"};
    static const std::vector<std::string> none;
    return role == "identifier" ? identifier
           : role == "grade"    ? grade
           : role == "feedback" ? feedback
                                : none;
}

namespace {

// Whether header `h` names the column: the name given, or (none given) one of Moodle's own,
// a trailing period aside.
bool names(const std::string& h, const std::string& name, const std::string& role, bool given) {
    if (h == name || given)
        return h == name;
    const std::string bare = !h.empty() && h.back() == '.' ? h.substr(0, h.size() - 1) : h;
    const std::vector<std::string>& known = localisedHeaders(role);
    return std::find(known.begin(), known.end(), bare) != known.end();
}

std::string where(const std::filesystem::path& path, int line) {
    return printable(path.string(), false) + ":" + std::to_string(line);
}

} // namespace

MoodleWorksheet readMoodleWorksheet(const std::filesystem::path& path,
                                    const WorksheetColumns& columns) {
    std::string text = readWholeFile(path);
    MoodleWorksheet sheet;
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) {
        sheet.bom = text.substr(0, 3);
        text = text.substr(3);
    }
    int line = 1;
    std::size_t i = 0;
    while (i < text.size()) {
        CsvRecord rec;
        const int startLine = line;
        for (;;) {
            CsvField f;
            const std::size_t start = i;
            if (i < text.size() && text[i] == '"') {
                ++i;
                for (;;) {
                    if (i >= text.size())
                        throw ParseError(where(path, startLine) +
                                         ": a quoted field is never closed");
                    if (text[i] == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                        f.value += '"';
                        i += 2;
                    } else if (text[i] == '"') {
                        ++i;
                        break;
                    } else {
                        line += text[i] == '\n';
                        f.value += text[i++];
                    }
                }
                if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
                    throw ParseError(where(path, line) + ": text after a quoted field's end");
            } else {
                while (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
                    f.value += text[i++];
            }
            f.raw = text.substr(start, i - start);
            rec.fields.push_back(f);
            if (i < text.size() && text[i] == ',') {
                ++i;
                continue;
            }
            if (i < text.size() && text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
                rec.end = "\r\n";
                i += 2;
            } else if (i < text.size()) {
                rec.end = std::string(1, text[i]);
                ++i;
            }
            ++line;
            break;
        }
        if (!sheet.records.empty() && rec.fields.size() == 1 && rec.fields[0].raw.empty()) {
            sheet.records.push_back(rec); // a blank line: kept as it is
            continue;
        }
        if (!sheet.records.empty() && rec.fields.size() != sheet.records.front().fields.size())
            throw ParseError(where(path, startLine) + ": " + std::to_string(rec.fields.size()) +
                             " fields, the header has " +
                             std::to_string(sheet.records.front().fields.size()));
        sheet.records.push_back(rec);
    }
    if (sheet.records.empty())
        throw ParseError(printable(path.string(), false) + ": empty, not a grading worksheet");
    const std::vector<CsvField>& head = sheet.records.front().fields;
    std::string headers;
    for (std::size_t c = 0; c < head.size(); ++c) {
        const std::string& h = head[c].value;
        headers += (headers.empty() ? "" : ", ") + printable(h, false);
        if (names(h, columns.identifier, "identifier", columns.given) && sheet.identifier < 0)
            sheet.identifier = int(c);
        if (names(h, columns.grade, "grade", columns.given) && sheet.grade < 0)
            sheet.grade = int(c);
        if (names(h, columns.feedback, "feedback", columns.given) && sheet.feedback < 0)
            sheet.feedback = int(c);
    }
    if (sheet.identifier < 0 || sheet.grade < 0 || sheet.feedback < 0)
        throw ParseError(printable(path.string(), false) + ": no column \"" +
                         printable(sheet.identifier < 0 ? columns.identifier
                                   : sheet.grade < 0    ? columns.grade
                                                        : columns.feedback,
                                   false) +
                         "\" (the headers read: " + headers +
                         "; Moodle's English, Catalan and Spanish headers are known; "
                         "--moodle-columns IDENTIFIER,GRADE,FEEDBACK names them in another "
                         "language; Feedback comments must be on in the assignment's settings)");
    return sheet;
}

std::string identifierDigits(const std::string& identifier) {
    std::string d;
    for (char c : identifier) {
        if (std::isdigit(static_cast<unsigned char>(c)))
            d += c;
        else if (!d.empty())
            break; // "Participant 12" only: the first run of digits
    }
    return d;
}

std::string writeMoodleWorksheet(const MoodleWorksheet& sheet,
                                 const std::map<std::string, WorksheetGrade>& grades,
                                 std::vector<std::string>* matched) {
    std::string out = sheet.bom;
    for (std::size_t r = 0; r < sheet.records.size(); ++r) {
        const CsvRecord& rec = sheet.records[r];
        const WorksheetGrade* g = nullptr;
        if (r > 0 && rec.fields.size() > std::size_t(sheet.identifier)) {
            const std::string id = identifierDigits(rec.fields[sheet.identifier].value);
            if (const auto it = grades.find(id); !id.empty() && it != grades.end()) {
                g = &it->second;
                if (matched)
                    matched->push_back(id);
            }
        }
        for (std::size_t c = 0; c < rec.fields.size(); ++c) {
            if (c)
                out += ',';
            if (g && int(c) == sheet.grade && !g->grade.empty())
                out += csvField(g->grade);
            else if (g && int(c) == sheet.feedback)
                out += csvField(g->feedback);
            else
                out += rec.fields[c].raw;
        }
        out += rec.end;
    }
    return out;
}

} // namespace llum::check
