// BVH fixtures generated in code: one per row of the docs/viewer.md §2 policy table (the names at
// the docs/viewer.md §2.20), and a table of malformed inputs with the exact error each must give.
// Shared by the motion tests, the CLI tests and the fuzz seed dumper, so that no data file lives in
// the repo.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mocast::testing {

// A two-joint skeleton with an End Site whose positions are easy to derive by hand:
//   frame 0: Hips at (1,2,3), no rotation: Chest at (1,12,3), Chest_End at (1,17,3)
//   frame 1: Hips at (4,5,6) turned 90° about Z (+Y → −X): Chest at (−6,5,6), Chest_End (−11,5,6)
// Line numbers matter to the malformed cases below: MOTION is line 16, the rows are 19 and 20.
inline std::string baseBvh() {
  return "HIERARCHY\n"                                                                 // 1
         "ROOT Hips\n"                                                                 // 2
         "{\n"                                                                         // 3
         "  OFFSET 0 0 0\n"                                                            // 4
         "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"  // 5
         "  JOINT Chest\n"                                                             // 6
         "  {\n"                                                                       // 7
         "    OFFSET 0 10 0\n"                                                         // 8
         "    CHANNELS 3 Zrotation Xrotation Yrotation\n"                              // 9
         "    End Site\n"                                                              // 10
         "    {\n"                                                                     // 11
         "      OFFSET 0 5 0\n"                                                        // 12
         "    }\n"                                                                     // 13
         "  }\n"                                                                       // 14
         "}\n"                                                                         // 15
         "MOTION\n"                                                                    // 16
         "Frames: 2\n"                                                                 // 17
         "Frame Time: 0.0333333\n"                                                     // 18
         "1 2 3 0 0 0 0 0 0\n"                                                         // 19
         "4 5 6 90 0 0 0 0 0\n";                                                       // 20
}

// baseBvh() with every occurrence of `from` replaced by `to` (the first one only if `once`).
inline std::string replaced(std::string text, const std::string& from, const std::string& to,
                            bool once = false) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
    if (once) break;
  }
  return text;
}
inline std::string baseWith(const std::string& from, const std::string& to) {
  return replaced(baseBvh(), from, to, true);
}

// The fixture corpus of docs/viewer.md §2.20, by the names it gives them (without .bvh).
inline std::vector<std::pair<std::string, std::string>> policyFixtures() {
  std::vector<std::pair<std::string, std::string>> f;
  f.push_back({"crlf", replaced(baseBvh(), "\n", "\r\n")});
  f.push_back({"cr_only", replaced(baseBvh(), "\n", "\r")});
  f.push_back({"tabs",
               "HIERARCHY\n"
               "ROOT\tHips\n"
               "{\n"
               "\tOFFSET\t0\t0\t0\n"
               "\tCHANNELS\t6\tXposition Yposition\tZposition \t Zrotation\vXrotation\fYrotation\n"
               "\tJOINT Chest\n"
               "\t{\n"
               "\t\tOFFSET 0\t10 \t0\n"
               "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
               "\t\tEnd Site\n"
               "\t\t{\n"
               "\t\t\tOFFSET 0 5 0\n"
               "\t\t}\n"
               "\t}\n"
               "}\n"
               "MOTION\n"
               "Frames:\t2\n"
               "Frame Time:\t0.0333333\n"
               "1\t2\t3\t0\t0\t0\t0\t0\t0\n"
               "\t4 5\t 6 90 0 0 0 0 0 \t\n"});
  f.push_back({"lowercase_keywords",
               "hierarchy\n"
               "root Hips\n"
               "{\n"
               "  offset 0 0 0\n"
               "  channels 6 xposition yposition zposition zrotation xrotation yrotation\n"
               "  joint Chest\n"
               "  {\n"
               "    Offset 0 10 0\n"
               "    Channels 3 ZROTATION XROTATION YROTATION\n"
               "    end site\n"
               "    {\n"
               "      OFFSET 0 5 0\n"
               "    }\n"
               "  }\n"
               "}\n"
               "motion\n"
               "frames: 2\n"
               "Frame time: 0.0333333\n"
               "1 2 3 0 0 0 0 0 0\n"
               "4 5 6 90 0 0 0 0 0\n"});
  // Row 0 = (1, 2, 3, 0, 0, 0, 0, 0, 0), row 1 = (4, 5, 6, 90, 0, 0, 1.2379e-06, 0, -0.35): the
  // Chest's small Z and Y turns leave its End Site (straight up its Y axis) where baseBvh has it.
  f.push_back(
      {"sci_notation",
       replaced(replaced(baseBvh(), "1 2 3 0 0 0 0 0 0", "1.0e+00 2E0 3e0 0e0 0.0E-5 -0 0 0 0"),
                "4 5 6 90 0 0 0 0 0", "4 +5 6.0 9.0e1 0 0 1.2379e-06 0 -3.5e-01")});
  // Row 0 = all zero: each tiny value underflows float and reads as 0 (docs/viewer.md §2.9).
  f.push_back(
      {"tiny_exponent", replaced(replaced(baseBvh(), "1 2 3 0 0 0 0 0 0",
                                          "1e-40 1e-400 -1e-45 1e-39 -1e-400 2.5e-320 0 0 0"),
                                 "OFFSET 0 5 0", "OFFSET 1e-40 5 1e-400")});
  // Same angles, different order. ArmZXY: R = Rz(90) Rx(90); ArmXYZ: R = Rx(90) Rz(90).
  // End Site offset (0,10,0): Rx(90)(0,10,0) = (0,0,10), Rz(90) keeps it: ArmZXY_End at
  // (5,0,0)+(0,0,10) = (5,0,10). Rz(90)(0,10,0) = (−10,0,0), Rx(90) keeps it: ArmXYZ_End at
  // (−5,0,0)+(−10,0,0) = (−15,0,0). Frame 1 also turns the root (ZYX order) 90° about Z:
  // (x,y,z) → (−y,x,z), so the ends go to (0,5,10) and (0,−15,0).
  f.push_back({"mixed_rot_order",
               "HIERARCHY\n"
               "ROOT Hips\n"
               "{\n"
               "  OFFSET 0 0 0\n"
               "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
               "  JOINT ArmZXY\n"
               "  {\n"
               "    OFFSET 5 0 0\n"
               "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
               "    End Site\n"
               "    {\n"
               "      OFFSET 0 10 0\n"
               "    }\n"
               "  }\n"
               "  JOINT ArmXYZ\n"
               "  {\n"
               "    OFFSET -5 0 0\n"
               "    CHANNELS 3 Xrotation Yrotation Zrotation\n"
               "    End Site\n"
               "    {\n"
               "      OFFSET 0 10 0\n"
               "    }\n"
               "  }\n"
               "}\n"
               "MOTION\n"
               "Frames: 2\n"
               "Frame Time: 0.0333333\n"
               "0 0 0 0 0 0 90 90 0 90 0 90\n"
               "0 0 0 90 0 0 90 90 0 90 0 90\n"});
  // Chest has 6 channels (Bandai style): its position channels say (1, 20, 3) against an OFFSET
  // of (0, 10, 0). Replace: Chest at root + (1,20,3) = (2,22,6); Add: root + (1,30,3) = (2,32,6).
  f.push_back({"nonroot_position",
               "HIERARCHY\n"
               "ROOT Hips\n"
               "{\n"
               "  OFFSET 0 0 0\n"
               "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
               "  JOINT Chest\n"
               "  {\n"
               "    OFFSET 0 10 0\n"
               "    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
               "    End Site\n"
               "    {\n"
               "      OFFSET 0 5 0\n"
               "    }\n"
               "  }\n"
               "}\n"
               "MOTION\n"
               "Frames: 1\n"
               "Frame Time: 0.0333333\n"
               "1 2 3 0 0 0 1 20 3 0 0 0\n"});
  // The root has no channels and stays at its OFFSET (1,2,3); Spine has one channel, Neck two,
  // Head none. Row: Spine Zrotation 90; Neck Xposition 7 (replaces OFFSET x), Yrotation 0.
  // Spine at (1,12,3); Neck at Spine + Rz(90)(7,4,0) = (1−4, 12+7, 3) = (−3,19,3);
  // Head at Neck + Rz(90)(0,2,0) = (−5,19,3).
  f.push_back({"root_zero_channels",
               "HIERARCHY\n"
               "ROOT Hips\n"
               "{\n"
               "  OFFSET 1 2 3\n"
               "  CHANNELS 0\n"
               "  JOINT Spine\n"
               "  {\n"
               "    OFFSET 0 10 0\n"
               "    CHANNELS 1 Zrotation\n"
               "    JOINT Neck\n"
               "    {\n"
               "      OFFSET 0 4 0\n"
               "      CHANNELS 2 Xposition Yrotation\n"
               "      JOINT Head\n"
               "      {\n"
               "        OFFSET 0 2 0\n"
               "      }\n"
               "    }\n"
               "  }\n"
               "}\n"
               "MOTION\n"
               "Frames: 1\n"
               "Frame Time: 0.0333333\n"
               "90 7 0\n"});
  f.push_back({"names_space_colon_dot",
               "HIERARCHY\n"
               "ROOT mixamorig:Hips\n"
               "{\n"
               "  OFFSET 0 0 0\n"
               "  CHANNELS 3 Xposition Yposition Zposition\n"
               "  JOINT   Bip01 Neck  \n"
               "  {\n"
               "    OFFSET 0 10 0\n"
               "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
               "    JOINT joint.001{\n"
               "      OFFSET 0 1 0\n"
               "      CHANNELS 3 Zrotation Xrotation Yrotation\n"
               "    }\n"
               "    JOINT \xC3\x89paule gauche\n"  // "Épaule gauche" in UTF-8
               "    {\n"
               "      OFFSET 1 0 0\n"
               "    }\n"
               "  }\n"
               "}\n"
               "MOTION\n"
               "Frames: 1\n"
               "Frame Time: 0.0333333\n"
               "0 0 0 0 0 0 0 0 0\n"});
  f.push_back({"duplicate_names",
               "HIERARCHY\n"
               "ROOT Hips\n"
               "{\n"
               "  OFFSET 0 0 0\n"
               "  CHANNELS 3 Xposition Yposition Zposition\n"
               "  JOINT Arm\n"
               "  {\n"
               "    OFFSET 1 0 0\n"
               "    CHANNELS 1 Zrotation\n"
               "  }\n"
               "  JOINT Arm\n"
               "  {\n"
               "    OFFSET -1 0 0\n"
               "    CHANNELS 1 Zrotation\n"
               "  }\n"
               "}\n"
               "MOTION\n"
               "Frames: 1\n"
               "Frame Time: 0.0333333\n"
               "0 0 0 10 20\n"});
  // An End Site with a name (ignored with a warning, line 10), one with a name and its brace on
  // the same line (line 19), and a real joint whose name ends in _End (not an End Site).
  f.push_back({"endsite_named",
               "HIERARCHY\n"
               "ROOT Hips\n"
               "{\n"
               "  OFFSET 0 0 0\n"
               "  CHANNELS 3 Xposition Yposition Zposition\n"
               "  JOINT LeftHand\n"
               "  {\n"
               "    OFFSET 1 0 0\n"
               "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
               "    End Site LeftHandEnd\n"
               "    {\n"
               "      OFFSET 2 0 0\n"
               "    }\n"
               "  }\n"
               "  JOINT RightHand\n"
               "  {\n"
               "    OFFSET -1 0 0\n"
               "    CHANNELS 3 Zrotation Xrotation Yrotation\n"
               "    End Site tip {\n"
               "      OFFSET -2 0 0\n"
               "    }\n"
               "  }\n"
               "  JOINT Head_End\n"
               "  {\n"
               "    OFFSET 0 3 0\n"
               "  }\n"
               "}\n"
               "MOTION\n"
               "Frames: 1\n"
               "Frame Time: 0.0333333\n"
               "0 0 0 0 0 0 0 0 0\n"});
  // Two roots share each row in declaration order: A's 3 position channels, then B's 6.
  // A at (1,2,3), A_End at (1,3,3); B at (10,0,0) turned 90° about Z, B's child at
  // (10,0,0) + Rz(90)(0,4,0) = (6,0,0).
  f.push_back({"multi_root",
               "HIERARCHY\n"
               "ROOT A\n"
               "{\n"
               "  OFFSET 0 0 0\n"
               "  CHANNELS 3 Xposition Yposition Zposition\n"
               "  End Site\n"
               "  {\n"
               "    OFFSET 0 1 0\n"
               "  }\n"
               "}\n"
               "ROOT B\n"
               "{\n"
               "  OFFSET 0 0 0\n"
               "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
               "  JOINT BChild\n"
               "  {\n"
               "    OFFSET 0 4 0\n"
               "  }\n"
               "}\n"
               "MOTION\n"
               "Frames: 1\n"
               "Frame Time: 0.0333333\n"
               "1 2 3 10 0 0 90 0 0\n"});
  f.push_back({"frames_mismatch_more",  // Frames: says 2, the file has 3 rows
               baseBvh() + "7 8 9 0 0 0 0 0 0\n"});
  f.push_back({"frames_mismatch_less", baseWith("Frames: 2", "Frames: 5")});
  f.push_back({"row_short", baseWith("1 2 3 0 0 0 0 0 0", "1 2 3 0 0 0 0 0")});  // line 19
  f.push_back({"wrapped_rows", baseWith("1 2 3 0 0 0 0 0 0", "1 2 3 0 0\n0 0 0 0")});
  f.push_back({"frame_time_29_97", baseWith("0.0333333", "0.033367")});
  f.push_back({"frame_time_zero", baseWith("0.0333333", "0")});
  f.push_back({"truncated", baseBvh().substr(0, baseBvh().size() - 7)});  // "4 5 6 90 0 "
  f.push_back({"motion_trailing_token", baseWith("MOTION", "MOTION animation_0")});
  return f;
}

inline std::string policyFixture(const std::string& name) {
  for (auto& [n, text] : policyFixtures())
    if (n == name) return text;
  return "";
}

// A malformed input and the one error it must give.
struct MalformedCase {
  std::string name;
  std::string ext;  // "bvh" or "txt" (exp-map), which picks the reader
  std::string text;
  std::string what;  // the exact error text
  int line;
  int col;
};

// A comma-separated exp-map row of `n` values (0, 0.001, 0.002, ...).
inline std::string expmapRow(int n, const std::string& at5 = "") {
  std::string row;
  for (int i = 0; i < n; ++i) {
    if (i) row += ',';
    row += (i == 5 && !at5.empty()) ? at5 : "0.00" + std::to_string(i % 10);
  }
  return row + "\n";
}

// `depth` joints, each nested in the one before (for the depth limit).
inline std::string deeplyNestedBvh(int depth) {
  std::string s = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\n";
  s.reserve(size_t(depth) * 24);
  for (int i = 1; i < depth; ++i) s += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
  return s;
}

inline std::vector<MalformedCase> malformedCases() {
  const std::string b = baseBvh();
  std::vector<MalformedCase> c;
  // Where a column is given, it points at the offending token (1-based), derived from the text.
  c.push_back({"empty", "bvh", "", "file is empty", 1, 1});
  c.push_back({"blank_lines_only", "bvh", "  \n\t\n\n", "file is empty", 1, 1});
  c.push_back({"not_bvh", "bvh", "hello world\n", "expected HIERARCHY, found 'hello'", 1, 1});
  c.push_back(
      {"hierarchy_only", "bvh", "HIERARCHY\n", "file ends inside the HIERARCHY section", 2, 1});
  c.push_back({"truncated_in_hierarchy", "bvh", b.substr(0, b.find("    CHANNELS 3")),
               "file ends inside the HIERARCHY section", 9, 1});
  c.push_back({"truncated_after_motion", "bvh", b.substr(0, b.find("Frames:")),
               "file ends after MOTION", 17, 1});
  c.push_back({"truncated_after_frames", "bvh", b.substr(0, b.find("Frame Time")),
               "expected 'Frame Time:' after Frames:, found ''", 18, 1});
  c.push_back({"nan_value", "bvh", baseWith("1 2 3 0 0 0", "1 2 3 nan 0 0"),
               "value in the motion row is not finite (NaN or infinity)", 19, 7});
  c.push_back({"inf_value", "bvh", baseWith("4 5 6 90", "4 5 6 -inf"),
               "value in the motion row is not finite (NaN or infinity)", 20, 7});
  c.push_back({"past_float_range", "bvh", baseWith("4 5 6 90", "4 5 1e39 90"),
               "value in the motion row is outside the float range", 20, 5});
  c.push_back({"offset_past_float_range", "bvh", baseWith("OFFSET 0 10 0", "OFFSET 0 -3.5e38 0"),
               "value in OFFSET is outside the float range", 8, 14});
  c.push_back({"offset_nan", "bvh", baseWith("OFFSET 0 10 0", "OFFSET 0 NaN 0"),
               "value in OFFSET is not finite (NaN or infinity)", 8, 14});
  c.push_back({"offset_two_numbers", "bvh", baseWith("OFFSET 0 10 0", "OFFSET 0 10"),
               "OFFSET needs 3 numbers, found 2", 8, 16});
  c.push_back({"offset_four_numbers", "bvh", baseWith("OFFSET 0 10 0", "OFFSET 0 10 0 4"),
               "OFFSET has more than 3 values", 8, 19});
  c.push_back({"offset_word", "bvh", baseWith("OFFSET 0 10 0", "OFFSET 0 ten 0"),
               "expected a number in OFFSET, found 'ten'", 8, 14});
  c.push_back({"row_too_long", "bvh", baseWith("4 5 6 90 0 0 0 0 0", "4 5 6 90 0 0 0 0 0 1"),
               "motion row has more than 9 values", 20, 20});
  c.push_back({"row_short", "bvh", baseWith("1 2 3 0 0 0 0 0 0", "1 2 3 0 0 0 0 0"),
               "motion row has 8 values, expected 9", 19, 16});
  c.push_back({"wrapped_rows", "bvh", baseWith("1 2 3 0 0 0 0 0 0", "1 2 3 0 0\n0 0 0 0"),
               "motion row has 5 values, expected 9", 19, 10});
  c.push_back({"comma_in_bvh_row", "bvh", baseWith("1 2 3 0", "1,2,3 0"),
               "unexpected character ',' after a number in the motion row", 19, 2});
  c.push_back({"missing_closing_brace", "bvh", replaced(b, "  }\n}\nMOTION", "  }\nMOTION", true),
               "MOTION before joint 'Hips' is closed", 15, 1});
  c.push_back({"motion_inside_joint", "bvh", replaced(b, "    }\n  }\n}\n", "    }\n", true),
               "MOTION before joint 'Chest' is closed", 14, 1});
  c.push_back({"missing_open_brace", "bvh",
               replaced(b, "  JOINT Chest\n  {\n", "  JOINT Chest\n", true),
               "expected '{' after joint 'Chest', found 'OFFSET'", 7, 5});
  c.push_back({"channels_7", "bvh",
               baseWith("CHANNELS 3 Zrotation Xrotation Yrotation",
                        "CHANNELS 7 Zrotation Xrotation Yrotation"),
               "CHANNELS count 7 is not 0 to 6", 9, 14});
  c.push_back({"channels_huge_count", "bvh",
               baseWith("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 1e30 Zrotation"),
               "CHANNELS count 1e30 is not 0 to 6", 9, 14});
  c.push_back({"channels_past_float_range", "bvh",
               baseWith("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 1e300 Zrotation"),
               "CHANNELS needs a whole channel count", 9, 14});
  c.push_back({"channels_negative", "bvh",
               baseWith("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS -1"),
               "CHANNELS count -1 is not 0 to 6", 9, 14});
  c.push_back(
      {"channels_fraction", "bvh",
       baseWith("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 2.5 Zrotation Xrotation"),
       "CHANNELS needs a whole channel count", 9, 14});
  c.push_back({"channels_glued_count", "bvh",
               baseWith("CHANNELS 3 Zrotation Xrotation Yrotation",
                        "CHANNELS 3Zrotation Xrotation Yrotation"),
               "CHANNELS needs a whole channel count", 9, 14});
  c.push_back(
      {"unknown_channel", "bvh",
       baseWith("Zrotation Xrotation Yrotation\n    End", "Zrotation Wrotation Yrotation\n    End"),
       "unknown channel 'Wrotation'", 9, 26});
  c.push_back(
      {"duplicate_channel", "bvh",
       baseWith("Zrotation Xrotation Yrotation\n    End", "Zrotation Xrotation Zrotation\n    End"),
       "channel 'Zrotation' appears twice", 9, 36});
  c.push_back({"channels_too_few_names", "bvh",
               baseWith("Zrotation Xrotation Yrotation\n    End", "Zrotation Xrotation\n    End"),
               "CHANNELS lists 2 names but declares 3", 9, 35});
  c.push_back({"channels_too_many_names", "bvh",
               baseWith("Zrotation Xrotation Yrotation\n    End",
                        "Zrotation Xrotation Yrotation Xposition\n    End"),
               "CHANNELS declares 3 but lists more names", 9, 46});
  c.push_back({"nul_bytes", "bvh", b.substr(0, 40) + std::string("\0\0\x01\x02", 4) + b.substr(40),
               "file contains binary data (a NUL byte)", 5, 0});  // byte 40 is on line 5
  static const char kPngHead[] = "\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x06\0\0\0";
  c.push_back({"binary_garbage", "bvh", std::string(kPngHead, sizeof kPngHead - 1),
               "file contains binary data (a NUL byte)", 3, 0});  // after \r\n and \n
  // Joint Ji is on line 3i + 2; J1000 would be the 1001st level.
  c.push_back({"nested_100000", "bvh", deeplyNestedBvh(100000), "joints nest more than 1000 deep",
               3002, 1});
  c.push_back({"joint_before_root", "bvh", "HIERARCHY\nJOINT Chest\n{\nOFFSET 0 0 0\n}\n",
               "JOINT before any ROOT", 2, 1});
  c.push_back({"joint_outside_root", "bvh",
               replaced(b, "MOTION\n", "JOINT Stray\n{\n  OFFSET 0 0 0\n}\nMOTION\n", true),
               "JOINT after the ROOT block was closed", 16, 1});
  c.push_back({"root_inside_joint", "bvh", baseWith("  JOINT Chest", "  ROOT Chest"),
               "ROOT inside another joint", 6, 3});
  c.push_back({"joint_in_end_site", "bvh",
               baseWith("      OFFSET 0 5 0\n", "      OFFSET 0 5 0\n      JOINT Tip\n"),
               "joint inside an End Site", 13, 7});
  c.push_back({"channels_in_end_site", "bvh",
               baseWith("      OFFSET 0 5 0\n", "      OFFSET 0 5 0\n      CHANNELS 1 Xrotation\n"),
               "CHANNELS inside an End Site", 13, 7});
  c.push_back({"joint_without_offset", "bvh", baseWith("    OFFSET 0 10 0\n", ""),
               "joint 'Chest' has no OFFSET", 13, 3});
  c.push_back({"second_offset", "bvh",
               baseWith("    OFFSET 0 10 0\n", "    OFFSET 0 10 0\n    OFFSET 0 1 0\n"),
               "second OFFSET for joint 'Chest'", 9, 5});
  c.push_back({"unmatched_close", "bvh", replaced(b, "}\nMOTION", "}\n}\nMOTION", true),
               "unmatched '}'", 16, 1});
  c.push_back({"unknown_keyword", "bvh", baseWith("  JOINT Chest", "  BONE Chest"),
               "unknown keyword 'BONE'", 6, 3});
  c.push_back(
      {"root_without_name", "bvh", baseWith("ROOT Hips", "ROOT   "), "ROOT has no name", 2, 1});
  c.push_back({"end_sight", "bvh", baseWith("End Site", "End Sight"),
               "expected 'Site' after 'End', found 'Sight'", 10, 9});
  c.push_back({"motion_before_root", "bvh", "HIERARCHY\nMOTION\nFrames: 0\nFrame Time: 1\n",
               "MOTION before any ROOT", 2, 1});
  c.push_back({"no_frames_line", "bvh", baseWith("Frames: 2", "Frame Count: 2"),
               "expected 'Frames:' after MOTION, found 'Frame'", 17, 1});
  c.push_back({"frames_negative", "bvh", baseWith("Frames: 2", "Frames: -3"),
               "Frames: needs a whole number of frames", 17, 9});
  c.push_back({"frames_fraction", "bvh", baseWith("Frames: 2", "Frames: 2.5"),
               "Frames: needs a whole number of frames", 17, 9});
  c.push_back({"frames_too_many", "bvh", baseWith("Frames: 2", "Frames: 3000000000"),
               "Frames: claims more than 2147483647 frames", 17, 9});
  c.push_back({"frames_past_float_range", "bvh", baseWith("Frames: 2", "Frames: 1e300"),
               "Frames: needs a whole number of frames", 17, 9});
  c.push_back({"frame_time_word", "bvh", baseWith("Frame Time: 0.0333333", "Frame Time: fast"),
               "expected a number in Frame Time, found 'fast'", 18, 13});
  c.push_back({"frame_time_nan", "bvh", baseWith("Frame Time: 0.0333333", "Frame Time: nan"),
               "value in Frame Time is not finite (NaN or infinity)", 18, 13});
  c.push_back({"frame_time_missing", "bvh", baseWith("Frame Time: 0.0333333\n", ""),
               "expected 'Frame Time:' after Frames:, found '1'", 18, 1});
  // Exp-map text (H3.6M 99 values, CMU 117).
  c.push_back({"expmap_empty", "txt", "\n\n", "file is empty", 1, 1});
  c.push_back({"expmap_98_values", "txt", expmapRow(98) + expmapRow(98),
               "first row has 98 values; cannot tell H3.6M (99) from CMU (117)", 1, 1});
  c.push_back({"expmap_second_row_98", "txt", expmapRow(99) + expmapRow(98) + expmapRow(99),
               "row has 98 values, expected 99", 2, 588});  // 98·5 + 97 commas, then the end
  c.push_back({"expmap_row_100", "txt", expmapRow(99) + expmapRow(100),
               "row has more than 99 values", 2, 594});  // the 99th comma
  c.push_back({"expmap_word", "txt", expmapRow(99) + expmapRow(99, "abc"),
               "expected a number, found 'abc'", 2, 31});  // value 5 at 6·5 + 1
  c.push_back({"expmap_nan", "txt", expmapRow(117) + expmapRow(117, "nan"),
               "value is not finite (NaN or infinity)", 2, 31});
  c.push_back({"expmap_past_float_range", "txt", expmapRow(99, "-1e39"),
               "value is outside the float range", 1, 31});
  // CMU's root translation is scaled x70 when read: 1e38 is a float, 7e39 is not.
  c.push_back({"expmap_cmu_root_past_float_range_scaled", "txt", "1e38" + expmapRow(117).substr(5),
               "root position is outside the float range once scaled x70", 1, 1});
  c.push_back({"expmap_spaces", "txt", replaced(expmapRow(99), ",", " "),
               "expected ',' between values", 1, 7});  // at the second value
  c.push_back({"expmap_nul", "txt", expmapRow(99) + std::string("\0", 1) + expmapRow(99),
               "file contains binary data (a NUL byte)", 2, 0});
  return c;
}

}  // namespace mocast::testing
