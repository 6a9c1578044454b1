// The accuracy options' and measures' names and labels: apart from the measurements, so that what only
// names them (the editor's panels, their tests) links no GL.
#include "accuracy.hpp"

namespace lightlab {

namespace {

constexpr EnumName<AccuracyOption> kOptions[] = {
    {AccuracyOption::Weighting, "weighting", "normal weighting"},
    {AccuracyOption::Weld, "weld", "weld"},
    {AccuracyOption::Shading, "shading", "shading"},
    {AccuracyOption::Msaa, "msaa", "MSAA"},
    {AccuracyOption::NormalMatrix, "normal-matrix", "normal matrix"}};
using Measure = AccuracyOptionReport::Measure;
constexpr EnumName<Measure> kMeasures[] = {
    {Measure::Error, "error", "error"},
    {Measure::DifferenceFromFile, "difference-from-file", "difference from the file's normals"},
    {Measure::Disagreement, "disagreement", "disagreement between the weightings"}};

}  // namespace

EnumTable<AccuracyOption> enumNames(AccuracyOption) {
  return enumTable(kOptions);
}
EnumTable<AccuracyOptionReport::Measure> enumNames(AccuracyOptionReport::Measure) {
  return enumTable(kMeasures);
}

const char* toString(AccuracyOption option) {
  return enumName(option);
}

const char* toString(AccuracyOptionReport::Measure measure) {
  return enumName(measure);
}

const char* measureLabel(AccuracyOptionReport::Measure measure) {
  return enumLabel(measure);
}

}  // namespace lightlab
