#include "engine/scene/aabb.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using skyglass::scene::Aabb;

TEST(Aabb, StartsEmptyAndGrows) {
  Aabb b;
  EXPECT_TRUE(b.empty());
  EXPECT_EQ(b.extent(), glm::vec3(0.0f));
  b.extend(glm::vec3(1, 2, 3));
  EXPECT_FALSE(b.empty());
  EXPECT_EQ(b.center(), glm::vec3(1, 2, 3));
  b.extend(glm::vec3(-1, 0, 5));
  EXPECT_EQ(b.min, glm::vec3(-1, 0, 3));
  EXPECT_EQ(b.max, glm::vec3(1, 2, 5));
  EXPECT_EQ(b.extent(), glm::vec3(2, 2, 2));
  EXPECT_FLOAT_EQ(b.radius(), std::sqrt(3.0f));
}

TEST(Aabb, ExtendByEmptyBoxChangesNothing) {
  Aabb a;
  a.extend(glm::vec3(1));
  a.extend(Aabb{});
  EXPECT_EQ(a.min, glm::vec3(1));
  EXPECT_EQ(a.max, glm::vec3(1));
}

TEST(Aabb, TransformedCoversRotatedCorners) {
  Aabb b;
  b.extend(glm::vec3(-1, -1, -1));
  b.extend(glm::vec3(1, 1, 1));
  const glm::mat4 m = glm::translate(glm::mat4(1), glm::vec3(10, 0, 0)) *
                      glm::rotate(glm::mat4(1), glm::radians(45.0f), glm::vec3(0, 1, 0));
  const Aabb t = b.transformed(m);
  EXPECT_NEAR(t.min.x, 10 - std::sqrt(2.0f), 1e-5f);
  EXPECT_NEAR(t.max.x, 10 + std::sqrt(2.0f), 1e-5f);
  EXPECT_NEAR(t.max.y, 1.0f, 1e-5f);
  EXPECT_TRUE(Aabb{}.transformed(m).empty());
}
