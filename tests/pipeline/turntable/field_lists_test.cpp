// One field list per serialised type (pipeline/core/fields.h): every listed type's list names
// every member, so an encoder, decoder or key cannot miss one. Adding a member to any of these
// structs without listing it fails here.
#include "formats/scene_fields.h"
#include "pipeline/engine/field_json.h"
#include "stages/environment/bake_settings_fields.h"
#include "stages/import/scene_facts.h"
#include "stages/publish/publish_stage.h"
#include "stages/render/render_fields.h"

#include <gtest/gtest.h>

namespace heliograph {
namespace {
using fieldlist::listedCount;
using fieldlist::memberCount;

#define EXPECT_EVERY_MEMBER_LISTED(T) EXPECT_EQ(listedCount<T>(), memberCount<T>()) << #T

TEST(FieldLists, EveryMemberOfEverySerialisedTypeIsListed) {
    EXPECT_EVERY_MEMBER_LISTED(scene::Scene);
    EXPECT_EVERY_MEMBER_LISTED(scene::Mesh);
    EXPECT_EVERY_MEMBER_LISTED(scene::Primvar<glm::vec3>);
    EXPECT_EVERY_MEMBER_LISTED(scene::SubdivisionTags);
    EXPECT_EVERY_MEMBER_LISTED(scene::GeomSubset);
    EXPECT_EVERY_MEMBER_LISTED(scene::Material);
    EXPECT_EVERY_MEMBER_LISTED(scene::TextureRef);
    EXPECT_EVERY_MEMBER_LISTED(scene::TextureTransform);
    EXPECT_EVERY_MEMBER_LISTED(scene::Instance);
    EXPECT_EVERY_MEMBER_LISTED(scene::Light);
    EXPECT_EVERY_MEMBER_LISTED(scene::Camera);
    EXPECT_EVERY_MEMBER_LISTED(render::RenderSettings);
    EXPECT_EVERY_MEMBER_LISTED(render::RenderPlan);
    EXPECT_EVERY_MEMBER_LISTED(bake::BakeSettings);
    EXPECT_EVERY_MEMBER_LISTED(import::SceneFacts);
    EXPECT_EVERY_MEMBER_LISTED(import::DomeFacts);
    EXPECT_EVERY_MEMBER_LISTED(publish::PublishParams);
}

// The check itself can fail: a struct whose list forgets its third member.
struct Forgetful {
    int a = 0;
    std::string b;
    float c = 0;
};
template <typename V>
void fields(V& v, Forgetful& f) {
    v("a", f.a);
    v("b", f.b);
}

TEST(FieldLists, AMemberMissingFromItsListIsCounted) {
    EXPECT_EQ(memberCount<Forgetful>(), 3u);
    EXPECT_EQ(listedCount<Forgetful>(), 2u);
}

TEST(FieldLists, MaterialTexturesAreTheSixSlotsInOrder) {
    scene::Material m;
    auto slots = scene::materialTextures(m);
    EXPECT_EQ(slots[0], &m.baseColorTexture);
    EXPECT_EQ(slots[3], &m.normalTexture);
    EXPECT_EQ(slots[5], &m.emissiveTexture);
    int textures = 0;
    auto count = [&](const char*, auto& f, auto...) {
        textures += std::is_same_v<std::decay_t<decltype(f)>, scene::TextureRef>;
    };
    fieldlist::visit(count, m);
    EXPECT_EQ(std::size_t(textures), slots.size()) << "a texture member that materialTextures does not return";
}

TEST(FieldLists, SceneFactsRoundTripAndRefuseMissingOrUnknownKeys) {
    import::SceneFacts f;
    f.meshes = 3;
    f.subdivide = {"/World/Cage"};
    f.needs.normalMaps = true;
    f.needs.draws = 7;
    f.textures = {"a.png"};
    f.upAxis = scene::UpAxis::Z;
    f.dome = import::DomeFacts{"/World/Sky", "sky.hdr", "latlong", 2.0f, 1.0f, {1, 0.5f, 0.25f}, {0, 0, 1, 0, 1, 0, -1, 0, 0}};
    nlohmann::json j = fieldlist::toJson(f);
    auto back = fieldlist::fromJson<import::SceneFacts>(j);
    EXPECT_EQ(fieldlist::toJson(back), j);
    EXPECT_TRUE(back.needs.normalMaps);
    ASSERT_TRUE(back.dome.has_value());
    EXPECT_EQ(back.dome->rotation[2], 1.0);

    nlohmann::json missing = j;
    missing["needs"].erase("normal_maps");
    EXPECT_THROW(fieldlist::fromJson<import::SceneFacts>(missing), std::runtime_error) << "no silent default";
    nlohmann::json unknown = j;
    unknown["needs"]["normalmaps"] = true;
    EXPECT_THROW(fieldlist::fromJson<import::SceneFacts>(unknown), std::runtime_error);
    nlohmann::json wrongType = j;
    wrongType["meshes"] = "three";
    try {
        fieldlist::fromJson<import::SceneFacts>(wrongType, "summary");
        ADD_FAILURE() << "a string for a count was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("summary.meshes"), std::string::npos) << e.what();
    }
    import::SceneFacts noDome;
    EXPECT_FALSE(fieldlist::fromJson<import::SceneFacts>(fieldlist::toJson(noDome)).dome.has_value());
}

TEST(FieldLists, KeysChangeWithEveryKeyedFieldAndOnlyThose) {
    auto keyOf = [](const bake::BakeSettings& s, bake::SettingKey which) {
        engine::KeyBuilder k;
        fieldlist::addToKey(k, s, [&](bake::SettingKey t) { return t == which; });
        return k.text();
    };
    const bake::BakeSettings base;
    bake::BakeSettings other = base;
    other.lobeTexels = 1.5f;
    EXPECT_NE(keyOf(base, bake::SettingKey::Environment), keyOf(other, bake::SettingKey::Environment));
    EXPECT_EQ(keyOf(base, bake::SettingKey::Lut), keyOf(other, bake::SettingKey::Lut)) << "the LUT does not depend on it";
    other = base;
    other.lutSize = 64;
    EXPECT_EQ(keyOf(base, bake::SettingKey::Environment), keyOf(other, bake::SettingKey::Environment));
    EXPECT_NE(keyOf(base, bake::SettingKey::Lut), keyOf(other, bake::SettingKey::Lut));

    publish::PublishParams p;
    engine::KeyBuilder a, b;
    fieldlist::addToKey(a, p);
    p.outDir = "elsewhere";
    fieldlist::addToKey(b, p);
    EXPECT_EQ(a.text(), b.text()) << "where it is published is not part of the key";
}

}  // namespace
}  // namespace heliograph
