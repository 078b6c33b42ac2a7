/* SPDX-License-Identifier: MIT OR Apache-2.0 */
// Stand-in for what Unreal Header Tool generates. Tests only.
#pragma once
