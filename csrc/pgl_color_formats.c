/* pgl_color_formats.c -- what a color surface's channels hold and how a value becomes
 * them: one layout per surface (pgl_color_layout_of) and the conversions that the color
 * write (pgl_blend.c), the clear and the resolve (pgl_framebuffer.c) share, so a clear
 * stores exactly what a draw of the same color stores.
 *
 * The rules are llvmpipe's (Mesa 22.3), each checked on it with moderngl's EGL context
 * by drawing values from a float texture into renderbuffers of each format (16384
 * values per format, chosen around every rounding edge) and reading them back:
 *  - unorm, n <= 23 bits: lp_build_clamped_float_to_unsigned_norm: clamp to [0, 1]
 *    (NaN -> 0), t = v * ((2^n - 1) / 2^n) + 2^(23 - n) in float32, whose low n
 *    mantissa bits are the result (pgl_unorm_bits).  8-bit targets take it with n = 8.
 *  - fewer bits than the blend type (RGBA4, RGB5_A1, RGB565 from unorm8; RGB10_A2 from
 *    unorm16): llvmpipe converts to its blend type first, then scale_bits() of
 *    lp_state_fs.c narrows: a right shift (truncation) when the bits dropped are no
 *    more than the bits kept, except for 4 bits, and otherwise the float path: the
 *    value / (2^src - 1) in float32, then the unorm rule for n bits (pgl_scale_bits).
 *    So RGB565's 5-bit red is u8 >> 3 (0 differences in 16384), RGBA4 is
 *    unorm4(u8 / 255) (0), RGB10_A2's 10-bit channels are u16 >> 6 (0) and its 2-bit
 *    alpha unorm2(u16 / 65535) (0).  The result is always one of the two nearest
 *    values, which ES 3.0 §2.1.6.2 allows ("rounding to nearest is preferred").
 *    Blending reads such a destination widened to the blend type by bit replication
 *    (scale_bits again: k << 3 | k >> 2 for 5 bits), which is also how the channel is
 *    stored (pgl_expand8: Mesa's sampler and readPixels read it so); blend_dst of the
 *    layout maps any stored byte to that widening.  With it an RGB565 / RGB5_A1 /
 *    RGBA4 SRC_ALPHA, ONE_MINUS_SRC_ALPHA blend equals llvmpipe's on every channel of
 *    256 random pixels.
 *  - half float (lp_build_float_to_half): truncated toward zero, finite overflow
 *    saturating to +-65504, infinities and NaN kept, signs kept (0 differences).
 *  - R11F_G11F_B10F: the same truncation without sign: negatives (and -inf) -> 0,
 *    finite overflow -> the largest (65024, 64512), +inf and NaN kept (0 differences).
 *  - integers: clamped to the channel's range (R8I: 300 -> 127, -300 -> -128; R8UI:
 *    0xFFFFFFFF -> 255, the uint32 compared unsigned), never wrapped.
 *  - sRGB: DEVIATION: llvmpipe encodes linear -> sRGB with a rational approximation
 *    built on rsqrtps (lp_bld_format_srgb.c, "error of max +-0.17"), which no portable
 *    code reproduces; here the code is the exact ES 3.0 eq. 3.26 value rounded to
 *    nearest (ties up), found as the number of code midpoints (k + 0.5) / 255, decoded
 *    to linear in double, that are <= v.  Measured: 646 of 8192 values differ from
 *    llvmpipe, each by 1 code (117 of the 255 midpoints).
 */
#include <string.h>
#include "pgl_backend.h"

/* sRGB tables, generated from pygl/webgl/texture_formats.py _srgb_to_linear (double):
 * pgl_srgb_decode[k] = float32(linear(k / 255)), so that a rendered sRGB texel equals an
 * uploaded one (tests/test_backend_formats.py checks all 256); pgl_srgb_threshold[k] =
 * linear((k + 0.5) / 255), the code midpoints. */
const float pgl_srgb_decode[256] = {
    0x0.0p+0f, 0x1.3e45680000000p-12f, 0x1.3e45680000000p-11f, 0x1.dd681c0000000p-11f,
    0x1.3e45680000000p-10f, 0x1.8dd6c20000000p-10f, 0x1.dd681c0000000p-10f, 0x1.167cba0000000p-9f,
    0x1.3e45680000000p-9f, 0x1.660e140000000p-9f, 0x1.8dd6c20000000p-9f, 0x1.b6a31c0000000p-9f,
    0x1.e1e31e0000000p-9f, 0x1.07c38c0000000p-8f, 0x1.1fcc2c0000000p-8f, 0x1.390ffa0000000p-8f,
    0x1.53936c0000000p-8f, 0x1.6f5ade0000000p-8f, 0x1.8c6a940000000p-8f, 0x1.aac6c00000000p-8f,
    0x1.ca73820000000p-8f, 0x1.eb74e20000000p-8f, 0x1.06e76c0000000p-7f, 0x1.18c2a60000000p-7f,
    0x1.2b4e0a0000000p-7f, 0x1.3e8b7c0000000p-7f, 0x1.527cd60000000p-7f, 0x1.6723ee0000000p-7f,
    0x1.7c82920000000p-7f, 0x1.929a880000000p-7f, 0x1.a96d920000000p-7f, 0x1.c0fd680000000p-7f,
    0x1.d94bbe0000000p-7f, 0x1.f25a440000000p-7f, 0x1.0615520000000p-6f, 0x1.135f3e0000000p-6f,
    0x1.210bb80000000p-6f, 0x1.2f1b8c0000000p-6f, 0x1.3d8f840000000p-6f, 0x1.4c68660000000p-6f,
    0x1.5ba6fa0000000p-6f, 0x1.6b4c040000000p-6f, 0x1.7b58420000000p-6f, 0x1.8bcc740000000p-6f,
    0x1.9ca9580000000p-6f, 0x1.adefaa0000000p-6f, 0x1.bfa0200000000p-6f, 0x1.d1bb740000000p-6f,
    0x1.e4425a0000000p-6f, 0x1.f735860000000p-6f, 0x1.054ad40000000p-5f, 0x1.0f31ba0000000p-5f,
    0x1.194fcc0000000p-5f, 0x1.23a55e0000000p-5f, 0x1.2e32c80000000p-5f, 0x1.38f8600000000p-5f,
    0x1.43f6780000000p-5f, 0x1.4f2d640000000p-5f, 0x1.5a9d760000000p-5f, 0x1.6647020000000p-5f,
    0x1.722a560000000p-5f, 0x1.7e47c80000000p-5f, 0x1.8a9fa40000000p-5f, 0x1.97323a0000000p-5f,
    0x1.a3ffd80000000p-5f, 0x1.b108d00000000p-5f, 0x1.be4d6c0000000p-5f, 0x1.cbcdfa0000000p-5f,
    0x1.d98ac60000000p-5f, 0x1.e7841c0000000p-5f, 0x1.f5ba480000000p-5f, 0x1.0216ca0000000p-4f,
    0x1.096f260000000p-4f, 0x1.10e65c0000000p-4f, 0x1.187c900000000p-4f, 0x1.2031e80000000p-4f,
    0x1.2806880000000p-4f, 0x1.2ffa920000000p-4f, 0x1.380e2a0000000p-4f, 0x1.4041740000000p-4f,
    0x1.4894940000000p-4f, 0x1.5107ac0000000p-4f, 0x1.599ade0000000p-4f, 0x1.624e4e0000000p-4f,
    0x1.6b221e0000000p-4f, 0x1.7416700000000p-4f, 0x1.7d2b660000000p-4f, 0x1.8661200000000p-4f,
    0x1.8fb7c00000000p-4f, 0x1.992f680000000p-4f, 0x1.a2c83a0000000p-4f, 0x1.ac82560000000p-4f,
    0x1.b65ddc0000000p-4f, 0x1.c05aec0000000p-4f, 0x1.ca79a80000000p-4f, 0x1.d4ba300000000p-4f,
    0x1.df1ca20000000p-4f, 0x1.e9a1200000000p-4f, 0x1.f447ca0000000p-4f, 0x1.ff10bc0000000p-4f,
    0x1.04fe0c0000000p-3f, 0x1.0a84fe0000000p-3f, 0x1.101d440000000p-3f, 0x1.15c6ee0000000p-3f,
    0x1.1b82080000000p-3f, 0x1.214ea60000000p-3f, 0x1.272cd40000000p-3f, 0x1.2d1ca20000000p-3f,
    0x1.331e1e0000000p-3f, 0x1.3931580000000p-3f, 0x1.3f56600000000p-3f, 0x1.458d420000000p-3f,
    0x1.4bd60e0000000p-3f, 0x1.5230d40000000p-3f, 0x1.589da00000000p-3f, 0x1.5f1c840000000p-3f,
    0x1.65ad8a0000000p-3f, 0x1.6c50c40000000p-3f, 0x1.73063e0000000p-3f, 0x1.79ce060000000p-3f,
    0x1.80a82e0000000p-3f, 0x1.8794c00000000p-3f, 0x1.8e93cc0000000p-3f, 0x1.95a55e0000000p-3f,
    0x1.9cc9860000000p-3f, 0x1.a400520000000p-3f, 0x1.ab49ce0000000p-3f, 0x1.b2a60a0000000p-3f,
    0x1.ba15120000000p-3f, 0x1.c196f40000000p-3f, 0x1.c92bbe0000000p-3f, 0x1.d0d37c0000000p-3f,
    0x1.d88e3e0000000p-3f, 0x1.e05c0e0000000p-3f, 0x1.e83cfc0000000p-3f, 0x1.f031160000000p-3f,
    0x1.f838660000000p-3f, 0x1.00297e0000000p-2f, 0x1.0440720000000p-2f, 0x1.0861160000000p-2f,
    0x1.0c8b700000000p-2f, 0x1.10bf860000000p-2f, 0x1.14fd600000000p-2f, 0x1.1945020000000p-2f,
    0x1.1d96760000000p-2f, 0x1.21f1be0000000p-2f, 0x1.2656e40000000p-2f, 0x1.2ac5ec0000000p-2f,
    0x1.2f3ede0000000p-2f, 0x1.33c1c00000000p-2f, 0x1.384e980000000p-2f, 0x1.3ce56c0000000p-2f,
    0x1.4186420000000p-2f, 0x1.4631200000000p-2f, 0x1.4ae60e0000000p-2f, 0x1.4fa5100000000p-2f,
    0x1.546e2c0000000p-2f, 0x1.59416c0000000p-2f, 0x1.5e1ed00000000p-2f, 0x1.6306640000000p-2f,
    0x1.67f82a0000000p-2f, 0x1.6cf4280000000p-2f, 0x1.71fa680000000p-2f, 0x1.770aec0000000p-2f,
    0x1.7c25bc0000000p-2f, 0x1.814adc0000000p-2f, 0x1.867a540000000p-2f, 0x1.8bb4280000000p-2f,
    0x1.90f8600000000p-2f, 0x1.9647000000000p-2f, 0x1.9ba0100000000p-2f, 0x1.a103940000000p-2f,
    0x1.a671920000000p-2f, 0x1.abea100000000p-2f, 0x1.b16d140000000p-2f, 0x1.b6faa40000000p-2f,
    0x1.bc92c60000000p-2f, 0x1.c2357e0000000p-2f, 0x1.c7e2d20000000p-2f, 0x1.cd9aca0000000p-2f,
    0x1.d35d6a0000000p-2f, 0x1.d92ab60000000p-2f, 0x1.df02b80000000p-2f, 0x1.e4e5700000000p-2f,
    0x1.ead2e80000000p-2f, 0x1.f0cb260000000p-2f, 0x1.f6ce2c0000000p-2f, 0x1.fcdc000000000p-2f,
    0x1.017a560000000p-1f, 0x1.048c180000000p-1f, 0x1.07a34a0000000p-1f, 0x1.0abfee0000000p-1f,
    0x1.0de2080000000p-1f, 0x1.11099a0000000p-1f, 0x1.1436a80000000p-1f, 0x1.1769320000000p-1f,
    0x1.1aa13e0000000p-1f, 0x1.1ddeca0000000p-1f, 0x1.2121de0000000p-1f, 0x1.246a7a0000000p-1f,
    0x1.27b8a00000000p-1f, 0x1.2b0c540000000p-1f, 0x1.2e65980000000p-1f, 0x1.31c46e0000000p-1f,
    0x1.3528dc0000000p-1f, 0x1.3892e00000000p-1f, 0x1.3c02800000000p-1f, 0x1.3f77bc0000000p-1f,
    0x1.42f29a0000000p-1f, 0x1.4673180000000p-1f, 0x1.49f93e0000000p-1f, 0x1.4d850a0000000p-1f,
    0x1.5116820000000p-1f, 0x1.54ada40000000p-1f, 0x1.584a780000000p-1f, 0x1.5becfe0000000p-1f,
    0x1.5f95380000000p-1f, 0x1.6343280000000p-1f, 0x1.66f6d40000000p-1f, 0x1.6ab03a0000000p-1f,
    0x1.6e6f600000000p-1f, 0x1.7234480000000p-1f, 0x1.75fef40000000p-1f, 0x1.79cf640000000p-1f,
    0x1.7da59e0000000p-1f, 0x1.8181a40000000p-1f, 0x1.8563780000000p-1f, 0x1.894b1c0000000p-1f,
    0x1.8d38920000000p-1f, 0x1.912bde0000000p-1f, 0x1.9525000000000p-1f, 0x1.9923fe0000000p-1f,
    0x1.9d28d80000000p-1f, 0x1.a133920000000p-1f, 0x1.a5442c0000000p-1f, 0x1.a95aac0000000p-1f,
    0x1.ad77100000000p-1f, 0x1.b1995e0000000p-1f, 0x1.b5c1980000000p-1f, 0x1.b9efbe0000000p-1f,
    0x1.be23d40000000p-1f, 0x1.c25dde0000000p-1f, 0x1.c69ddc0000000p-1f, 0x1.cae3d20000000p-1f,
    0x1.cf2fc00000000p-1f, 0x1.d381aa0000000p-1f, 0x1.d7d9940000000p-1f, 0x1.dc377e0000000p-1f,
    0x1.e09b6a0000000p-1f, 0x1.e5055c0000000p-1f, 0x1.e975560000000p-1f, 0x1.edeb5c0000000p-1f,
    0x1.f2676c0000000p-1f, 0x1.f6e98c0000000p-1f, 0x1.fb71bc0000000p-1f, 0x1.0000000000000p+0f,
};
static const double pgl_srgb_threshold[255] = {
    0x1.3e45677c176f7p-13, 0x1.dd681b3a23272p-12, 0x1.8dd6c15b1d4b4p-11,
    0x1.167cba8c94818p-10, 0x1.660e146b9a5d5p-10, 0x1.b59f6e4aa0393p-10,
    0x1.02986414d30a8p-9, 0x1.2a61110455f87p-9, 0x1.5229bdf3d8e66p-9,
    0x1.79f26ae35bd45p-9, 0x1.a1e5a03a8a4b8p-9, 0x1.cbf734477e0eap-9,
    0x1.f8680590912c3p-9, 0x1.13a0be3e98ad6p-8, 0x1.2c4665c6bc58dp-8,
    0x1.4629793a399b2p-8, 0x1.614e60755415cp-8, 0x1.7db96ca0c99dbp-8,
    0x1.9b6ed95fb6dbep-8, 0x1.ba72cde4cb5cbp-8, 0x1.dac95df18329cp-8,
    0x1.fc768ac1bd734p-8, 0x1.0fbf21f2dc48bp-7, 0x1.21f234061c55cp-7,
    0x1.34d662df32ddep-7, 0x1.486d8e075e9d7p-7, 0x1.5cb98d9e25461p-7,
    0x1.71bc32a59ad48p-7, 0x1.87774749cc7c7p-7, 0x1.9dec8f23ba5c1p-7,
    0x1.b51dc7783fa2cp-7, 0x1.cd0ca7733ec86p-7, 0x1.e5bae05f5ea9bp-7,
    0x1.ff2a1dda9da48p-7, 0x1.0cae0303fc81ep-6, 0x1.1a291cdf30865p-6,
    0x1.28072a5a9656bp-6, 0x1.3648f6d71d8d6p-6, 0x1.44ef4b4ef6b8fp-6,
    0x1.53faee688f618p-6, 0x1.636ca4889ebeep-6, 0x1.73452fe3532a8p-6,
    0x1.8385508caeef9p-6, 0x1.942dc48821f77p-6, 0x1.a53f47d76ca88p-6,
    0x1.b6ba9488d7614p-6, 0x1.c8a062c4c9087p-6, 0x1.daf168dac6650p-6,
    0x1.edae5b4de330ep-6, 0x1.006bf67056983p-5, 0x1.0a3767504c7e5p-5,
    0x1.1439d7f87bcfcp-5, 0x1.1e739f4abdd1dp-5, 0x1.28e5135e29decp-5,
    0x1.338e8983f0649p-5, 0x1.3e70564c063c4p-5, 0x1.498acd89a2d59p-5,
    0x1.54de4257938cep-5, 0x1.606b071c66585p-5, 0x1.6c316d8e6dd5fp-5,
    0x1.7831c6b7a0a45p-5, 0x1.846c62f955ceep-5, 0x1.90e1920fdffcfp-5,
    0x1.9d91a31608f92p-5, 0x1.aa7ce4886f088p-5, 0x1.b7a3a448c57bfp-5,
    0x1.c5062fa0f9c9dp-5, 0x1.d2a4d3463e6bcp-5, 0x1.e07fdb5bfcb10p-5,
    0x1.ee979376ae979p-5, 0x1.fcec469ea1beap-5, 0x1.05bf1fa952341p-4,
    0x1.0d26e3c54ebeap-4, 0x1.14ad945d08395p-4, 0x1.1c5355e946f20p-4,
    0x1.24184ca308d88p-4, 0x1.2bfc9c84a7aeep-4, 0x1.3400694af6b4bp-4,
    0x1.3c23d67658242p-4, 0x1.4467074bcad41p-4, 0x1.4cca1ed5f04cbp-4,
    0x1.554d3fe60b982p-4, 0x1.5df08d14f9172p-4, 0x1.66b428c41f9a3p-4,
    0x1.6f98351e5b03dp-4, 0x1.789cd418e0ac3p-4, 0x1.81c227741dc31p-4,
    0x1.8b0850bc8fe6cp-4, 0x1.946f714b98254p-4, 0x1.9df7aa4848999p-4,
    0x1.a7a11ca82cd66p-4, 0x1.b16be9300d4bap-4, 0x1.bb583074add2fp-4,
    0x1.c56612db878e0p-4, 0x1.cf95b09b7e3e9p-4, 0x1.d9e729bd913dep-4,
    0x1.e45a9e1d883c9p-4, 0x1.eef02d6a9be77p-4, 0x1.f9a7f7281a9acp-4,
    0x1.02410d57049f7p-3, 0x1.07bf5b94e038ap-3, 0x1.0d4ef5cf430b2p-3,
    0x1.12efeb7311b7ap-3, 0x1.18a24bd8bbe9ep-3, 0x1.1e66264484130p-3,
    0x1.243b89e6c58e7p-3, 0x1.2a2285dc393e7p-3, 0x1.301b292e38aa5p-3,
    0x1.362582d2ffac5p-3, 0x1.3c41a1adecb79p-3, 0x1.426f948fbfc2ap-3,
    0x1.48af6a36d7de5p-3, 0x1.4f01314f6f860p-3, 0x1.5564f873d7af8p-3,
    0x1.5bdace2cb1a52p-3, 0x1.6262c0f127b38p-3, 0x1.68fcdf2724b0dp-3,
    0x1.6fa937238a690p-3, 0x1.7667d72a66f40p-3, 0x1.7d38cd6f28febp-3,
    0x1.841c2814d30efp-3, 0x1.8b11f52e2dc70p-3, 0x1.921a42bdf9328p-3,
    0x1.99351eb71d1f9p-3, 0x1.a06296fcd88fep-3, 0x1.a7a2b962f040bp-3,
    0x1.aef593addc584p-3, 0x1.b65b3392f5354p-3, 0x1.bdd3a6b89f6dap-3,
    0x1.c55efab676fe7p-3, 0x1.ccfd3d1579b04p-3, 0x1.d4ae7b5030badp-3,
    0x1.dc72c2d2d9a61p-3, 0x1.e44a20fb8e727p-3, 0x1.ec34a31a6d0bap-3,
    0x1.f4325671be06cp-3, 0x1.fc4348361ab77p-3, 0x1.0233c2c7494c2p-2,
    0x1.064f8dca68079p-2, 0x1.0a750baa9e48ep-2, 0x1.0ea442e792158p-2,
    0x1.12dd39fa6c334p-2, 0x1.171ff755e9548p-2, 0x1.1b6c81666af88p-2,
    0x1.1fc2de920806bp-2, 0x1.242315389d222p-2, 0x1.288d2bb3dcb8fp-2,
    0x1.2d0128575ed21p-2, 0x1.317f1170b096fp-2, 0x1.3606ed4763a0bp-2,
    0x1.3a98c21d1d042p-2, 0x1.3f34962da4213p-2, 0x1.43da6faef137fp-2,
    0x1.488a54d13bc08p-2, 0x1.4d444bbf088cap-2, 0x1.52085a9d37af8p-2,
    0x1.56d6878b122dap-2, 0x1.5baed8a2577aep-2, 0x1.609153f74abf7p-2,
    0x1.657dff98bfed0p-2, 0x1.6a74e190289f5p-2, 0x1.6f75ffe1a0cbdp-2,
    0x1.7481608bfb427p-2, 0x1.79970988cdfcep-2, 0x1.7eb700cc7e40ep-2,
    0x1.83e14c464c95ap-2, 0x1.8915f1e0608a5p-2, 0x1.8e54f77fd4546p-2,
    0x1.939e6304c03f7p-2, 0x1.98f23a4a45f6dp-2, 0x1.9e5083269ba34p-2,
    0x1.a3b9436b16e19p-2, 0x1.a92c80e43791bp-2, 0x1.aeaa4159b27fbp-2,
    0x1.b4328a8e7be4cp-2, 0x1.b9c56240d1c5dp-2, 0x1.bf62ce2a462aap-2,
    0x1.c50ad3ffc933bp-2, 0x1.cabd7971b30b6p-2, 0x1.d07ac42bcdb4ap-2,
    0x1.d642b9d55eb89p-2, 0x1.dc15601130b24p-2, 0x1.e1f2bc7d9cba7p-2,
    0x1.e7dad4b493b2ap-2, 0x1.edcdae4ba7709p-2, 0x1.f3cb4ed413cc2p-2,
    0x1.f9d3bbdac78d3p-2, 0x1.ffe6fae86d3d9p-2, 0x1.030288c0b9edep-1,
    0x1.061702930bb95p-1, 0x1.0930eda934ca4p-1, 0x1.0c504cbf2cdcbp-1,
    0x1.0f75228edec23p-1, 0x1.129f71d02c75dp-1, 0x1.15cf3d38f323ep-1,
    0x1.1904877d0f24ep-1, 0x1.1c3f534e5fea6p-1, 0x1.1f7fa35ccbe1dp-1,
    0x1.22c57a564448dp-1, 0x1.2610dae6c8f66p-1, 0x1.2961c7b86c18ap-1,
    0x1.2cb8437355e5cp-1, 0x1.301450bdc8433p-1, 0x1.3375f23c225fep-1,
    0x1.36dd2a90e443ep-1, 0x1.3a49fc5cb2567p-1, 0x1.3dbc6a3e58d7bp-1,
    0x1.413476d2cf4ffp-1, 0x1.44b224b53bf63p-1, 0x1.4835767ef70a3p-1,
    0x1.4bbe6ec78e26bp-1, 0x1.4f4d1024c7885p-1, 0x1.52e15d2aa54a8p-1,
    0x1.567b586b689d0p-1, 0x1.5a1b047794ed6p-1, 0x1.5dc063ddf3091p-1,
    0x1.616b792b94359p-1, 0x1.651c46ebd53f5p-1, 0x1.68d2cfa861812p-1,
    0x1.6c8f15e935e12p-1, 0x1.70511c34a3c67p-1, 0x1.7418e50f5406ap-1,
    0x1.77e672fc49c8ep-1, 0x1.7bb9c87ce563fp-1, 0x1.7f92e810e7316p-1,
    0x1.8371d436725acp-1, 0x1.87568f6a0f9ddp-1, 0x1.8b411c26b009bp-1,
    0x1.8f317ce5afb41p-1, 0x1.9327b41ed8677p-1, 0x1.9723c44864499p-1,
    0x1.9b25afd7007b1p-1, 0x1.9f2d793dcfaf0p-1, 0x1.a33b22ee6cbcfp-1,
    0x1.a74eaf58ed2a6p-1, 0x1.ab6820ebe3af4p-1, 0x1.af877a1462b18p-1,
    0x1.b3acbd3dfebc1p-1, 0x1.b7d7ecd2d0ee1p-1, 0x1.bc090b3b79646p-1,
    0x1.c0401adf219b9p-1, 0x1.c47d1e237ecd4p-1, 0x1.c8c0176cd4465p-1,
    0x1.cd09091df5b72p-1, 0x1.d157f598497d4p-1, 0x1.d5acdf3bcae8cp-1,
    0x1.da07c8670c7a9p-1, 0x1.de68b3773a1c8p-1, 0x1.e2cfa2c81b55ap-1,
    0x1.e73c98b41576fp-1, 0x1.ebaf97942dc34p-1, 0x1.f028a1c00b92bp-1,
    0x1.f4a7b98dfa6ecp-1, 0x1.f92ce152ec2b6p-1, 0x1.fdb81b627af91p-1,
};

uint32_t pgl_unorm_bits(float v, int32_t n)
{
    n = n < 1 ? 1 : n > 23 ? 23 : n;
    float scale = (float)((1u << n) - 1u) / (float)(1u << n);   /* exact */
    float t = pgl_clamp01(v) * scale + (float)(1u << (23 - n));
    uint32_t bits;
    memcpy(&bits, &t, 4);
    return bits & ((1u << n) - 1u);
}

uint32_t pgl_scale_bits(uint32_t u, int32_t src, int32_t dst)
{
    if (dst >= src)
        return u;
    int32_t delta = src - dst;
    if (delta <= dst && dst != 4)
        return u >> delta;
    return pgl_unorm_bits((float)u / (float)((1u << src) - 1u), dst);
}

uint8_t pgl_expand8(uint32_t k, int32_t n)
{
    /* k widened to 8 bits by bit replication (pgl_api.h): what Mesa's sampler and
     * readPixels read a low-precision channel as */
    return (uint8_t)pgl_replicate(k, n, 8);
}

uint32_t pgl_replicate(uint32_t k, int32_t n, int32_t to)
{
    uint32_t r = 0;
    for (int32_t sh = to - n; sh > -n; sh -= n)
        r |= sh >= 0 ? k << sh : k >> -sh;
    return r & ((1u << to) - 1u);
}

float pgl_unorm_float(float v, int32_t n)
{
    n = n < 1 ? 1 : n > 16 ? 16 : n;
    uint32_t k = pgl_scale_bits(pgl_unorm_bits(v, 16), 16, n);
    return (float)((double)k / (double)((1u << n) - 1u));
}

static float from_bits(uint32_t u)
{
    float f;
    memcpy(&f, &u, 4);
    return f;
}

static uint32_t to_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    return u;
}

float pgl_half_trunc(float v)
{
    uint32_t u = to_bits(v), sign = u & 0x80000000u, a = u & 0x7FFFFFFFu;
    if (a >= 0x7F800000u)          /* inf, NaN */
        return v;
    if (a >= 0x477FE000u)          /* 65504, the largest half */
        a = 0x477FE000u;
    else if (a < 0x38800000u)      /* below 2^-14: half denormals, steps of 2^-24 */
        a = to_bits(floorf(from_bits(a) * 16777216.0f) / 16777216.0f);
    else                           /* 10 mantissa bits */
        a &= ~0x1FFFu;
    return from_bits(sign | a);
}

float pgl_ufloat_trunc(float v, int32_t mbits)
{
    mbits = mbits < 5 ? 5 : mbits > 6 ? 6 : mbits;
    if (v != v)
        return v;
    if (!(v > 0.0f))
        return 0.0f;
    uint32_t a = to_bits(v);
    uint32_t largest = 0x47000000u | (((1u << mbits) - 1u) << (23 - mbits));
    if (a >= 0x7F800000u)
        return v;                  /* +inf */
    if (a >= largest)
        return from_bits(largest);
    if (a < 0x38800000u) {         /* denormals: steps of 2^-(14 + mbits) */
        float step = (float)(1u << (14 + mbits));
        return floorf(v * step) / step;
    }
    return from_bits(a & ~((1u << (23 - mbits)) - 1u));
}

uint32_t pgl_srgb_code(float v)
{
    double x = (double)pgl_clamp01(v);
    uint32_t lo = 0, hi = 255;    /* the code: thresholds [0, code) are <= x */
    while (lo < hi) {
        uint32_t mid = (lo + hi) / 2u;
        if (pgl_srgb_threshold[mid] <= x)
            lo = mid + 1u;
        else
            hi = mid;
    }
    return lo;
}

float pgl_encode_float(const pgl_color_layout *l, int32_t c, float v)
{
    return pgl_encode_channel(l, l->cls, c, v);
}

uint32_t pgl_encode_int(const pgl_color_layout *l, int32_t c, uint32_t v)
{
    return l->cls == PGL_CL_INT ? pgl_clamp_int(v, l->bits[c], 1) :
                                  pgl_clamp_int(v, l->bits[c], 0);
}

/* Bits of a channel: 0 (the storage's own) or out of range -> def. */
static int32_t channel_bits(int32_t bits, int32_t lo, int32_t hi, int32_t def)
{
    return bits >= lo && bits <= hi ? bits : def;
}

/* The class of a float surface's encoding (RGBA32F). */
static int32_t float_class(const pgl_surface *s, uint32_t present)
{
    int32_t half = 1, small = 1;
    for (int32_t c = 0; c < 4; c++) {
        if (!((present >> c) & 1u))
            continue;
        half &= s->bits[c] == 16;
        small &= s->bits[c] == 11 || s->bits[c] == 10;
    }
    return present == 0 ? PGL_CL_F32 : half ? PGL_CL_F16 : small ? PGL_CL_UF : PGL_CL_F32;
}

int32_t pgl_color_layout_of(const pgl_surface *s, pgl_color_layout *l)
{
    memset(l, 0, sizeof *l);
    l->present = ~(uint32_t)s->absent & 0xFu;
    l->cls = PGL_CL_NONE;
    switch (s->format) {
    case PGL_FMT_RGBA8:
        l->cls = PGL_CL_UNORM8;
        for (int32_t c = 0; c < 4; c++) {
            l->bits[c] = s->encoding == PGL_ENC_UNORM ? channel_bits(s->bits[c], 1, 8, 8) : 8;
            if (l->bits[c] < 8 && ((l->present >> c) & 1u))
                l->cls = PGL_CL_UNORM8_LOW;
            if (l->bits[c] >= 8) {   /* identities (every draw builds them: keep it cheap) */
                for (uint32_t u = 0; u < 256; u++)
                    l->requant[c][u] = l->blend_dst[c][u] = (uint8_t)u;
                continue;
            }
            for (uint32_t u = 0; u < 256; u++) {
                uint32_t k = pgl_scale_bits(u, 8, l->bits[c]);
                l->requant[c][u] = pgl_expand8(k, l->bits[c]);
                l->blend_dst[c][u] = (uint8_t)pgl_replicate(k, l->bits[c], 8);
            }
        }
        break;
    case PGL_FMT_RGBA32F:
        l->cls = s->encoding == PGL_ENC_UNORM ? PGL_CL_UNORM :
                 s->encoding == PGL_ENC_SRGB ? PGL_CL_SRGB :
                 s->encoding == PGL_ENC_FLOAT ? float_class(s, l->present) : PGL_CL_F32;
        for (int32_t c = 0; c < 4; c++)
            l->bits[c] = l->cls == PGL_CL_UNORM ? channel_bits(s->bits[c], 1, 16, 16) :
                         l->cls == PGL_CL_UF ? (s->bits[c] == 10 ? 5 : 6) : 32;
        break;
    case PGL_FMT_RGBA32I: case PGL_FMT_RGBA32UI:
        l->cls = s->format == PGL_FMT_RGBA32I ? PGL_CL_INT : PGL_CL_UINT;
        for (int32_t c = 0; c < 4; c++)
            l->bits[c] = s->encoding == PGL_ENC_INT ? channel_bits(s->bits[c], 1, 32, 32) : 32;
        break;
    default:
        break;
    }
    return l->cls;
}
