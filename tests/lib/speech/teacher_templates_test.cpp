// speech_docks' `adapt: templates` (docs/speech.md, "Adaptation"): the phonetic
// templates made of heard takes, their matching rule beside the sentences, and the
// heard-takes file's round trip and refusals.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "docks.h"
#include "heard_takes.h"
#include "teacher_templates.h"

namespace irl::speech {
namespace {

HeardTake take(int label, std::vector<PhonemeSequence> phonemes) {
  HeardTake t;
  t.label = label;
  t.recording = fmt::format("{:016x}", phonemes.size() * 7 + static_cast<std::size_t>(label));
  for (std::size_t i = 0; i < phonemes.size(); ++i) t.texts.push_back(fmt::format("h{}", i));
  t.phonemes = std::move(phonemes);
  return t;
}

TEST(TeacherTemplates, OnePerStringAndClassWeightedByTheTakesThatGaveIt) {
  // Class 0's two takes both heard {1,2,3}; class 1's take heard it too, and {4,5}; an
  // empty hypothesis and a string repeated within a take count for nothing.
  const std::vector<HeardTake> takes{take(0, {{1, 2, 3}, {}, {1, 2, 3}}), take(0, {{1, 2, 3}}),
                                     take(1, {{4, 5}, {1, 2, 3}})};
  const auto t = make_templates(takes, 10);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].phonemes, (PhonemeSequence{1, 2, 3}));
  EXPECT_EQ(t[0].label, 0);
  EXPECT_EQ(t[0].takes, 2);
  EXPECT_EQ(t[0].others, 1);
  EXPECT_DOUBLE_EQ(t[0].weight(), 2.0 / 3.0);
  EXPECT_EQ(t[1].phonemes, (PhonemeSequence{4, 5}));
  EXPECT_DOUBLE_EQ(t[1].weight(), 1.0);
  EXPECT_EQ(t[2].label, 1);
  EXPECT_DOUBLE_EQ(t[2].weight(), 1.0 / 3.0);
  // Only the first hypothesis of each take: class 1's {1,2,3} is its second.
  const auto first = make_templates(takes, 1);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_DOUBLE_EQ(first[0].weight(), 1.0);
  EXPECT_EQ(first[1].phonemes, (PhonemeSequence{4, 5}));
}

TEST(TeacherTemplates, AHypothesisThatIsATemplateWinsUnlessOneIsASentence) {
  // Sentences: {1,2,3,4} of class 0, {5,6} of class 2. The teacher's takes of class 1
  // were heard as {7,8,9}.
  const std::vector<PhonemeSequence> sentences{{1, 2, 3, 4}, {5, 6}};
  const auto templates = make_templates({take(1, {{7, 8, 9}})}, 10);
  // Heard {1,2,3,5} (the sentence of class 0 at 1), then {7,8,9}: the template wins
  // over the nearer sentence of another class, confidence its weight, 1.
  const std::vector<PhonemeSequence> heard{{1, 2, 3, 5}, {7, 8, 9}};
  const Match s = best_match(heard, sentences);
  ASSERT_EQ(s.sentence, 0);
  ASSERT_EQ(s.distance, 1u);
  const TemplateMatch t = exact_template(heard, templates);
  EXPECT_EQ(t.hypothesis, 1);
  EXPECT_EQ(t.template_index, 0);
  EXPECT_DOUBLE_EQ(t.confidence, 1.0);
  EXPECT_TRUE(template_wins(s, t));
  // A hypothesis one phoneme from the template ({7,8}) is no template match: DOCKS decides.
  EXPECT_EQ(exact_template({{7, 8}}, templates).template_index, -1);
  EXPECT_FALSE(template_wins(best_match({{7, 8}}, sentences), exact_template({{7, 8}}, templates)));
  // A hypothesis that is a sentence ({5,6}) beats the template heard beside it.
  const std::vector<PhonemeSequence> both{{7, 8, 9}, {5, 6}};
  ASSERT_EQ(best_match(both, sentences).distance, 0u);
  EXPECT_FALSE(template_wins(best_match(both, sentences), exact_template(both, templates)));
  // No templates: the sentence, always.
  EXPECT_FALSE(template_wins(s, exact_template(heard, {})));
}

TEST(TeacherTemplates, AmongTemplatesHeardTheHeaviestAndItsWeightIsTheConfidence) {
  // {5,6} heard once for class 0 and three times for class 1: weights 1/4 and 3/4; {9}
  // once for class 2, weight 1, but later in the hypotheses.
  const auto templates = make_templates(
      {take(0, {{5, 6}}), take(1, {{5, 6}}), take(1, {{5, 6}}), take(1, {{5, 6}}), take(2, {{9}})},
      10);
  ASSERT_EQ(templates.size(), 3u);
  const TemplateMatch t = exact_template({{5, 6}}, templates);
  EXPECT_EQ(templates[static_cast<std::size_t>(t.template_index)].label, 1);
  EXPECT_DOUBLE_EQ(t.confidence, 0.75);
  const TemplateMatch both = exact_template({{5, 6}, {9}}, templates);
  EXPECT_EQ(templates[static_cast<std::size_t>(both.template_index)].label, 2);
  EXPECT_EQ(both.hypothesis, 1);
}

TEST(HeardTakes, RoundTripAndRefusals) {
  const std::vector<std::string> classes{"go_left", "go_right", "grasp"};
  std::vector<HeardTake> takes{take(0, {{1, 2}, {}}), take(2, {})};
  takes[0].texts = {"go left", "uh"};
  const std::string text = heard_takes_to_text(takes, classes);
  const auto back = heard_takes_from_text(text, "heard.txt", classes);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].label, 0);
  EXPECT_EQ(back[0].recording, takes[0].recording);
  EXPECT_EQ(back[0].texts, takes[0].texts);
  EXPECT_EQ(back[0].phonemes, takes[0].phonemes);
  EXPECT_EQ(back[1].label, 2);
  EXPECT_TRUE(back[1].texts.empty());
  EXPECT_EQ(heard_takes_to_text(back, classes), text);

  auto error = [&](const std::string& t, const std::vector<std::string>& c) {
    try {
      heard_takes_from_text(t, "heard.txt", c);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(text.substr(0, text.size() - 30), classes).find("truncated"), std::string::npos);
  std::string altered = text;
  altered[altered.find("go left")] = 'x';
  EXPECT_NE(error(altered, classes).find("checksum mismatch"), std::string::npos);
  EXPECT_NE(error(text, {"go_left", "go_right"}).find("heard.txt:2: made for other classes"),
            std::string::npos);
}

}  // namespace
}  // namespace irl::speech
