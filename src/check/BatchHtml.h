// report.html and each student's page (docs/teachers.md, "Read the report"): the class at a
// glance, one sortable and filterable table, a page per student; one folder, relative links.
#pragma once

#include "llum/check/Check.h"
#include "llum/core/Messages.h"

#include <filesystem>
#include <string>
#include <vector>

namespace llum::check {

/// What the class's report shows beside its rows.
struct ClassReport {
    std::filesystem::path input;           ///< the batch's folder or zip, as given
    std::filesystem::path outDir;          ///< where report.html goes
    std::string grading;                   ///< gradingLine's
    double max = 10.0;                     ///< the rubric's scale
    std::vector<double> grades;            ///< one per row; < 0: none
    std::vector<std::string> classNotes;   ///< what of the download was left out, and why
    std::string similarHtml;               ///< similarSection's
    Language language = Language::English; ///< the pages' words (--lang); ids stay as they are
};

/// gradingLine's words in `language` (English: gradingLine's own).
std::string gradingLine(const Exercise& exercise, const Rubric& rubric, Language language);

/// A row's reason (BatchEntry::error: no usable pair, the budget, llum's own error, ...) in
/// `language`: each reason llum writes in its catalogue's words, the names and numbers in it
/// as they are; a reason it does not know (an archive's, the system's) as it is.
std::string localisedReason(const std::string& reason, Language language);

/// The sentence of a diagnosis id (the catalogue's "mistake.<id>"), or `fallback` when the
/// catalogue has none.
std::string mistakeSentence(const std::string& id, Language language, const std::string& fallback);

/// The row's category in the report: "no-pair" for a submission without a usable pair,
/// else its verdict ("pass", "fail", "error", "inconclusive").
std::string reportCategory(const BatchEntry& b);

/// Where a diagnosis is, as the teacher knows the files ("student.frag:41"); empty without a
/// line.
std::string diagnosisPlace(const Diagnosis& d, const CheckReport& r);

/// The student's page, relative to OUT: students/<folder>/index.html.
std::string studentPagePath(const BatchEntry& b);

/// OUT/report.html: the counts per category, the grade histogram, the most frequent
/// mistakes (students each), the rows to look at first, one table (a row per student:
/// name, grade, verdict, stage, mistakes, probes, time; its headers sort, a text box and a
/// box per category filter: inline JavaScript, nothing online), the similar pairs.
std::string classReportHtml(const std::vector<BatchEntry>& entries, const ClassReport& c);

/// OUT/students/<folder>/index.html: the row's verdict and grade, its error or compile error
/// (once), its mistakes with their file:line, each probe's student, reference and difference
/// images side by side, and the shaders as checked with the diagnosed lines marked (from
/// `vertexSource`/`fragmentSource`, empty when not kept).
std::string studentPageHtml(const BatchEntry& b, const ClassReport& c, double grade,
                            const std::string& vertexSource, const std::string& fragmentSource);

} // namespace llum::check
