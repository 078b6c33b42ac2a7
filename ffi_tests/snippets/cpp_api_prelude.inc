/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* What the C API section's C++ snippet takes as given: where the shoulder
 * joint is (metres, thorax axes). */
const glm::vec3 gh_position(0.17f, -0.03f, 0.19f);
