/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* A library that says it has ABI 1.0 and exports nothing else: the Python
   bindings must refuse it by its version, before they look for the other
   exports (test_shoulder_ik.py). */
unsigned int sik_version(void);
unsigned int sik_version(void) { return 1u << 16; }
