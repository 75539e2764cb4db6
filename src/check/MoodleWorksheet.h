#pragma once
// Moodle's offline grading worksheet (an assignment's "Download grading worksheet"), read and
// written back with the grade and the feedback filled and every other byte as downloaded.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace llum::check {

/// One field as it is in the file: its bytes (quotes included) and its value.
struct CsvField {
    std::string raw, value;
};
struct CsvRecord {
    std::vector<CsvField> fields;
    std::string end; ///< the record's line end as read: "\r\n", "\n" or "" (the last)
};

/// A worksheet as read: the BOM, the records (the first the header), which columns are the
/// identifier, the grade and the feedback.
struct MoodleWorksheet {
    std::string bom; ///< "\xEF\xBB\xBF" when the file starts with one
    std::vector<CsvRecord> records;
    int identifier = -1, grade = -1, feedback = -1;
};

/// The column names (the header's, as in the teacher's Moodle language) llum looks for. By
/// default Moodle's own in English, Catalan and Spanish (localisedHeaders; a trailing period
/// ignored, as Moodle's Catalan pack writes "Comentaris de retroacció."); with `given`
/// (`--moodle-columns IDENTIFIER,GRADE,FEEDBACK`, for another language) only these three.
struct WorksheetColumns {
    std::string identifier = "Identifier", grade = "Grade", feedback = "Feedback comments";
    bool given = false;
};
/// Moodle's worksheet headers for `role` ("identifier", "grade" or "feedback") in English,
/// Catalan and Spanish, English first.
const std::vector<std::string>& localisedHeaders(const std::string& role);
/// Parses "A,B,C" (three names, none empty); throws UsageError.
WorksheetColumns parseWorksheetColumns(const std::string& text);

/// Reads `path` (RFC 4180: quoted fields, "" inside them, CR LF or LF; a UTF-8 BOM kept). Throws
/// IoError when it cannot be read, ParseError naming the file and the line for a field that
/// is never closed, a record with another number of fields than the header, or a header
/// without the three columns (the message lists the headers read).
MoodleWorksheet readMoodleWorksheet(const std::filesystem::path& path,
                                    const WorksheetColumns& columns = {});

/// The participant's id of an Identifier ("Participant 123456", whatever the word): its
/// digits, or empty when it has none.
std::string identifierDigits(const std::string& identifier);

/// What llum writes for one participant: the grade (empty: the field left as read) and the
/// feedback.
struct WorksheetGrade {
    std::string grade, feedback;
};
/// The worksheet's bytes with each row whose identifier's digits are in `grades` given its
/// grade and feedback (csvField: quoted as needed, no formula), every other field and every
/// line end as read. `matched` gets the ids found.
std::string writeMoodleWorksheet(const MoodleWorksheet& sheet,
                                 const std::map<std::string, WorksheetGrade>& grades,
                                 std::vector<std::string>* matched = nullptr);

} // namespace llum::check
