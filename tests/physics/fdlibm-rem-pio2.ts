/**
 * fdlibm 5.3's own reduction x − n·π/2 on 79 arguments, the reference for det-reduce.ts
 * (issue 26): `__ieee754_rem_pio2(x, y)` of netlib's fdlibm 5.3 (e_rem_pio2.c and k_rem_pio2.c,
 * read from the copy at github.com/biosbits/fdlibm), compiled with gcc 12.2
 * `-O0 -fno-strict-aliasing -ffp-contract=off` on x86-64 (SSE2 doubles, no excess precision, no
 * fused multiply-add) and called on each x; its n and the bits of y[0] and y[1], printed as hex.
 * Nothing here comes from det-reduce.ts.
 *
 * The first 23 rows are arguments that reach fdlibm's rarer branches (each row's comment says
 * which), found by searching arguments with the branches counted and by construction: near
 * k·π/2 and the high-word bounds of e_rem_pio2.c; 400 million random large arguments for a zero
 * chunk; (N + 1/4)·π/2 for a piece of exactly 2^24. The other 56 are random arguments over
 * every exponent, both signs, and the extremes (±DBL_MAX, 2^20·π/2's neighbours, π, 3π/2).
 */

/** [x, n, y[0], y[1]]: x and y as the hex of their IEEE-754 bits. */
export type RemPio2Row = readonly [x: string, n: number, y0: string, y1: string];

export const FDLIBM_REM_PIO2: readonly RemPio2Row[] = [
  // Within 8 ulps of π/2: |y| < 2^−49, where the medium path would take a third step.
  ['3ff921fb54442d11', 1, 'bcdd1a62633145c0', 'b97b839800000000'],
  ['3ff921fb54442d12', 1, 'bcd91a62633145c0', 'b97b839800000000'],
  // High word 0x4002d97c, past 3π/4: the medium path, n = 2.
  ['4002d97c80000000', 2, 'bfe921fb5110b461', 'bc6a626331000000'],
  ['4002d97c806ac965', 2, 'bfe921fb4f658ecd', 'bc6a626331000000'],
  // Just below the high word of π (n = 2): cancels more than the quick check assumes.
  ['400921fa00000000', 2, 'bec54442d184698a', '3b6ccf0000000000'],
  ['400921fa00000001', 2, 'bec54442d174698a', '3b6ccf0000000000'],
  // Just below the high word of 16π (n = 32): the first n without the quick check.
  ['404921fa00000000', 32, 'bf054442d184698a', '3bacceba3f91f1a0'],
  ['404921fa00000001', 32, 'bf054442d174698a', '3bacceba3f91f1a0'],
  // A first step that cancels 17 bits: the second step.
  ['407a81bdc8f65980', 270, 'bf7949e98e0f9a75', '3bedb10000000000'],
  ['40b320178e31bce8', 3117, 'bfb483de64a90939', '3bcc900000000000'],
  // High word 0x413921fb, next to 2^20·π/2: the last medium-size word.
  ['413921fb54442d10', 1048576, 'be208d313198a2e0', 'babb839800000000'],
  ['413921fb54442d11', 1048576, 'be1d1a62633145c0', 'babb839a252049c1'],
  ['413921fb54442d12', 1048576, 'be191a62633145c0', 'babb839a252049c1'],
  ['c13921fb54442d10', -1048576, '3e208d313198a2e0', '3abb839800000000'],
  // Just past (N + 1/4)·π/2 in [2^21, 2^22): the fraction’s top piece is exactly 2^24 and is split.
  ['414fa7bad507054f', 5, '3fd921fb549067ba', 'bc65625fdf0155e6'],
  ['414fa7bad5070550', 5, '3fd921fb551067ba', 'bc65625fdf0155f6'],
  ['414c0a2486a36e72', 7, 'bfd921fb55affd12', 'bc7c79cca18cdeae'],
  // A sixth piece of π/2 would move y[1] here.
  ['4148d446fabe8f3b', 0, '3fdb84b57612fad6', '3bca45ae992b1a81'],
  // The leading chunk of x·2/π’s fraction is zero: recomputed with one more chunk of 2/π.
  ['41d7681cc9b2df8e', 0, 'bec023a655bb51f8', 'bb6814aece40ea72'],
  // Two leading zero chunks: the recompute takes two chunks, and a zero is chopped.
  ['64079951e8e3f98d', 2, 'be91798344cf0b46', '3b3bcacf6d3fea48'],
  ['4781b24670c8d0d6', 0, 'be978bcc80772ab4', 'bb3c0f6e0d7c7451'],
  // The product’s lowest chunk is zero: the carry of 1 − fraction passes over it.
  ['52eac1f87f2cc997', 6, 'bfe198f12f56a05a', 'bc8d6c465397ba1b'],
  ['4524bc6e2f43dc58', 6, 'bfc8151e94d74c56', '3c68f064ecfb08aa'],
  // Random arguments over every exponent, and the extremes.
  ['3ff921fb2feee8d6', 1, 'be822aa221234c4c', 'bb298a2e03707300'],
  ['bff921fbb306251e', -1, 'be97b07e016e59da', '3b298a2e03707300'],
  ['bff921fbc9617166', -1, 'be9d4751136e59da', '3b298a2e03707300'],
  ['4002d97c375b6a96', 1, '3fe921fa34e55027', '3c8cb3b399e00000'],
  ['400921fb54442d18', 2, 'bca1a62633145c07', '392f1976b7ed8fc0'],
  ['c00921fbdae24c37', -2, 'beb0d3c3e3d72ced', '3b398a2e03707300'],
  ['4012d97c7f3321d2', 3, 'bcaa79394c9e8a0a', 'b94456737b06ea20'],
  ['c01f6a7934c3361b', -5, '3ece9240486b07d8', 'bb500c0000000000'],
  ['c035fdbc20fc226b', -14, 'becba03d7ae11d3d', 'bb53500000000000'],
  ['c03ab41a662991ed', -17, '3ee46bdbbf996044', '3b82c80000000000'],
  ['403dd859bb3fdfdb', 19, 'bee71a22b63a7aa7', '3b846c0000000000'],
  ['c0407e4cb470398e', -21, '3edd6e4204f72a12', '3b61855c64839700'],
  ['4042106d7b56449a', 23, '3efad8a88611a84a', '3b916a0000000000'],
  ['4043a28b6c958934', 25, 'befda7f740dee4e7', '3b740c0000000000'],
  ['c043a28bf9236e0f', -25, '3ee82c754afdc9ce', 'bb740c0000000000'],
  ['404534ac0e6fe1ab', 27, 'be75348c2f72181e', '3b1cda4b4647c000'],
  ['c046c6ca95d12a17', -29, '3f02e8c9ec6fffa5', 'bba61b8000000000'],
  ['4046c6cbc45dc8e2', 29, '3d200016d61b58ca', 'b9c8ef43b1a542d7'],
  ['c04921fc0b0360bd', -32, 'bef6d7e674972ced', '3b798a2e03707300'],
  ['c05019c501fbacd9', -41, '3d451a7383c5c858', 'b9e72fda00000000'],
  ['c12921f83004c28a', -524287, '3e0703d63fe4f95a', '3aa15596b4ad051d'],
  ['4130000000000000', 667544, '3fd58e8ec12c0aa8', '3c795c955afd3e80'],
  ['c130000000000000', -667544, 'bfd58e8ec12c0aa8', 'bc795c955afd3e80'],
  ['c39f5b3535085878', -5, '3fc98b2f2b303474', '3c66e63648a6cb69'],
  ['c4cb82504a871c9c', -6, 'bfd726826dc2d1c0', '3c4a7cdc621c6c2d'],
  ['467cdb659e143284', 3, 'bfd5a37766485b94', 'bc413626f040bb89'],
  ['4942a834997a9652', 6, '3fe7e6ea21ebd81b', 'bc87ac91f747ed5e'],
  ['4cc4781f0fd4b2c0', 4, 'bfe4b7fa24c201a3', '3c8d251a9712ccc3'],
  ['ce3beae351832901', -2, '3f79e1d27a020a40', 'bc112362ec6a7a94'],
  ['4f2fb07057730c07', 4, '3fd3bac53206cf9e', 'bc7c7a3d8fc9b368'],
  ['d28d22a6d5edc316', -7, 'bfe135f000798848', 'bc81c3b93a49bfed'],
  ['d620702bc3ecaf8e', -2, '3fd74620c4b8ba50', 'bc5dd60e9565b4de'],
  ['56ae3688a20ffd08', 6, '3fbe91064c0dcf75', 'bc4fe5a0c4ec8532'],
  ['d72855c6ce641c5c', -2, 'bfe3efd9a8617b70', 'bc7ebd18a6e8ad82'],
  ['d7fca11a02541c84', -1, 'bfe152f4017138db', 'bc642000d5ee8ee5'],
  ['d973631ba11baf55', 0, '3fd5b2629c601463', '3c78e8d583aadeaa'],
  ['5c689d315208a3ec', 2, '3fd907b636aee389', '3c5abc93c0df3178'],
  ['5d88247e3d7a9e2a', 1, 'bfd7e15d9e273e8a', '3c6eae0a1dde9904'],
  ['e00606c42b2c48e4', -1, 'bfdb0a9ff2383f75', '3c785fc6a72632c6'],
  ['e0671a853333e39e', -3, 'bfde02511ecb76d7', 'bc5b49146dc6e2bd'],
  ['636877864b007baa', 2, '3fd41c9a6867810b', 'bc776d5085bb6c0f'],
  ['656a1f46fe862639', 2, '3fe2badcb5feea05', 'bc8563797b0decd9'],
  ['e5ee1d54f9d4bac3', -3, '3fdb63900f93c065', '3c6632a7e5656465'],
  ['e9a795a9df47eedc', -4, '3fe5a7f10dd9bf4e', '3c72cfa72cb88ad3'],
  ['6e0159cefad4ecc6', 3, '3fe21029b35d2184', '3c7338552436ebc3'],
  ['eeceec9153379598', -3, 'bfe01b6fb049ae31', 'bc211096e8ab2362'],
  ['f0230c56cf9d3774', 0, '3fe646fdcfcea862', 'bc7bea83dadfdfc0'],
  ['f0e26e3deac60fca', -1, '3fce83123cb56a49', '3c5ef1e5fc805115'],
  ['72b2e96b4cf33758', 4, 'bfe012249ee83a19', '3c66e0af32b86e04'],
  ['7702bd2759af7324', 1, '3fa2e0306c8b5494', 'bc4cc305c15ed2f9'],
  ['f80f783c425f639b', 0, 'bfd6b16098a9cec0', 'bc70cdd801284cc3'],
  ['78da5a987633fbc0', 5, 'bfe3339549da9ae4', '3c87a8ecea10ff60'],
  ['fcb2c40b59acdc14', -7, 'bfe51cdedab3a744', 'bc8cfd9ba8458936'],
  ['fcfe3544a2f4b43c', 0, 'bfb312108378212b', 'bc5bf558d301bb3b'],
  ['7fefffffffffffff', 2, 'bf7453020ff06b39', 'bc1afad10278554c'],
  ['ffefffffffffffff', -2, '3f7453020ff06b39', '3c1afad10278554c'],
];
