# benign: 300 small loops in one function
# expect: ok
# class: benign
from typing import List


def f(CF: CoordFrame) -> List[Part]:
    total = 0
    for i in range(1):
        total += i * 0
    for i in range(2):
        total += i * 1
    for i in range(3):
        total += i * 2
    for i in range(4):
        total += i * 3
    for i in range(5):
        total += i * 4
    for i in range(6):
        total += i * 5
    for i in range(7):
        total += i * 6
    for i in range(1):
        total += i * 7
    for i in range(2):
        total += i * 8
    for i in range(3):
        total += i * 9
    for i in range(4):
        total += i * 10
    for i in range(5):
        total += i * 11
    for i in range(6):
        total += i * 12
    for i in range(7):
        total += i * 13
    for i in range(1):
        total += i * 14
    for i in range(2):
        total += i * 15
    for i in range(3):
        total += i * 16
    for i in range(4):
        total += i * 17
    for i in range(5):
        total += i * 18
    for i in range(6):
        total += i * 19
    for i in range(7):
        total += i * 20
    for i in range(1):
        total += i * 21
    for i in range(2):
        total += i * 22
    for i in range(3):
        total += i * 23
    for i in range(4):
        total += i * 24
    for i in range(5):
        total += i * 25
    for i in range(6):
        total += i * 26
    for i in range(7):
        total += i * 27
    for i in range(1):
        total += i * 28
    for i in range(2):
        total += i * 29
    for i in range(3):
        total += i * 30
    for i in range(4):
        total += i * 31
    for i in range(5):
        total += i * 32
    for i in range(6):
        total += i * 33
    for i in range(7):
        total += i * 34
    for i in range(1):
        total += i * 35
    for i in range(2):
        total += i * 36
    for i in range(3):
        total += i * 37
    for i in range(4):
        total += i * 38
    for i in range(5):
        total += i * 39
    for i in range(6):
        total += i * 40
    for i in range(7):
        total += i * 41
    for i in range(1):
        total += i * 42
    for i in range(2):
        total += i * 43
    for i in range(3):
        total += i * 44
    for i in range(4):
        total += i * 45
    for i in range(5):
        total += i * 46
    for i in range(6):
        total += i * 47
    for i in range(7):
        total += i * 48
    for i in range(1):
        total += i * 49
    for i in range(2):
        total += i * 50
    for i in range(3):
        total += i * 51
    for i in range(4):
        total += i * 52
    for i in range(5):
        total += i * 53
    for i in range(6):
        total += i * 54
    for i in range(7):
        total += i * 55
    for i in range(1):
        total += i * 56
    for i in range(2):
        total += i * 57
    for i in range(3):
        total += i * 58
    for i in range(4):
        total += i * 59
    for i in range(5):
        total += i * 60
    for i in range(6):
        total += i * 61
    for i in range(7):
        total += i * 62
    for i in range(1):
        total += i * 63
    for i in range(2):
        total += i * 64
    for i in range(3):
        total += i * 65
    for i in range(4):
        total += i * 66
    for i in range(5):
        total += i * 67
    for i in range(6):
        total += i * 68
    for i in range(7):
        total += i * 69
    for i in range(1):
        total += i * 70
    for i in range(2):
        total += i * 71
    for i in range(3):
        total += i * 72
    for i in range(4):
        total += i * 73
    for i in range(5):
        total += i * 74
    for i in range(6):
        total += i * 75
    for i in range(7):
        total += i * 76
    for i in range(1):
        total += i * 77
    for i in range(2):
        total += i * 78
    for i in range(3):
        total += i * 79
    for i in range(4):
        total += i * 80
    for i in range(5):
        total += i * 81
    for i in range(6):
        total += i * 82
    for i in range(7):
        total += i * 83
    for i in range(1):
        total += i * 84
    for i in range(2):
        total += i * 85
    for i in range(3):
        total += i * 86
    for i in range(4):
        total += i * 87
    for i in range(5):
        total += i * 88
    for i in range(6):
        total += i * 89
    for i in range(7):
        total += i * 90
    for i in range(1):
        total += i * 91
    for i in range(2):
        total += i * 92
    for i in range(3):
        total += i * 93
    for i in range(4):
        total += i * 94
    for i in range(5):
        total += i * 95
    for i in range(6):
        total += i * 96
    for i in range(7):
        total += i * 97
    for i in range(1):
        total += i * 98
    for i in range(2):
        total += i * 99
    for i in range(3):
        total += i * 100
    for i in range(4):
        total += i * 101
    for i in range(5):
        total += i * 102
    for i in range(6):
        total += i * 103
    for i in range(7):
        total += i * 104
    for i in range(1):
        total += i * 105
    for i in range(2):
        total += i * 106
    for i in range(3):
        total += i * 107
    for i in range(4):
        total += i * 108
    for i in range(5):
        total += i * 109
    for i in range(6):
        total += i * 110
    for i in range(7):
        total += i * 111
    for i in range(1):
        total += i * 112
    for i in range(2):
        total += i * 113
    for i in range(3):
        total += i * 114
    for i in range(4):
        total += i * 115
    for i in range(5):
        total += i * 116
    for i in range(6):
        total += i * 117
    for i in range(7):
        total += i * 118
    for i in range(1):
        total += i * 119
    for i in range(2):
        total += i * 120
    for i in range(3):
        total += i * 121
    for i in range(4):
        total += i * 122
    for i in range(5):
        total += i * 123
    for i in range(6):
        total += i * 124
    for i in range(7):
        total += i * 125
    for i in range(1):
        total += i * 126
    for i in range(2):
        total += i * 127
    for i in range(3):
        total += i * 128
    for i in range(4):
        total += i * 129
    for i in range(5):
        total += i * 130
    for i in range(6):
        total += i * 131
    for i in range(7):
        total += i * 132
    for i in range(1):
        total += i * 133
    for i in range(2):
        total += i * 134
    for i in range(3):
        total += i * 135
    for i in range(4):
        total += i * 136
    for i in range(5):
        total += i * 137
    for i in range(6):
        total += i * 138
    for i in range(7):
        total += i * 139
    for i in range(1):
        total += i * 140
    for i in range(2):
        total += i * 141
    for i in range(3):
        total += i * 142
    for i in range(4):
        total += i * 143
    for i in range(5):
        total += i * 144
    for i in range(6):
        total += i * 145
    for i in range(7):
        total += i * 146
    for i in range(1):
        total += i * 147
    for i in range(2):
        total += i * 148
    for i in range(3):
        total += i * 149
    for i in range(4):
        total += i * 150
    for i in range(5):
        total += i * 151
    for i in range(6):
        total += i * 152
    for i in range(7):
        total += i * 153
    for i in range(1):
        total += i * 154
    for i in range(2):
        total += i * 155
    for i in range(3):
        total += i * 156
    for i in range(4):
        total += i * 157
    for i in range(5):
        total += i * 158
    for i in range(6):
        total += i * 159
    for i in range(7):
        total += i * 160
    for i in range(1):
        total += i * 161
    for i in range(2):
        total += i * 162
    for i in range(3):
        total += i * 163
    for i in range(4):
        total += i * 164
    for i in range(5):
        total += i * 165
    for i in range(6):
        total += i * 166
    for i in range(7):
        total += i * 167
    for i in range(1):
        total += i * 168
    for i in range(2):
        total += i * 169
    for i in range(3):
        total += i * 170
    for i in range(4):
        total += i * 171
    for i in range(5):
        total += i * 172
    for i in range(6):
        total += i * 173
    for i in range(7):
        total += i * 174
    for i in range(1):
        total += i * 175
    for i in range(2):
        total += i * 176
    for i in range(3):
        total += i * 177
    for i in range(4):
        total += i * 178
    for i in range(5):
        total += i * 179
    for i in range(6):
        total += i * 180
    for i in range(7):
        total += i * 181
    for i in range(1):
        total += i * 182
    for i in range(2):
        total += i * 183
    for i in range(3):
        total += i * 184
    for i in range(4):
        total += i * 185
    for i in range(5):
        total += i * 186
    for i in range(6):
        total += i * 187
    for i in range(7):
        total += i * 188
    for i in range(1):
        total += i * 189
    for i in range(2):
        total += i * 190
    for i in range(3):
        total += i * 191
    for i in range(4):
        total += i * 192
    for i in range(5):
        total += i * 193
    for i in range(6):
        total += i * 194
    for i in range(7):
        total += i * 195
    for i in range(1):
        total += i * 196
    for i in range(2):
        total += i * 197
    for i in range(3):
        total += i * 198
    for i in range(4):
        total += i * 199
    for i in range(5):
        total += i * 200
    for i in range(6):
        total += i * 201
    for i in range(7):
        total += i * 202
    for i in range(1):
        total += i * 203
    for i in range(2):
        total += i * 204
    for i in range(3):
        total += i * 205
    for i in range(4):
        total += i * 206
    for i in range(5):
        total += i * 207
    for i in range(6):
        total += i * 208
    for i in range(7):
        total += i * 209
    for i in range(1):
        total += i * 210
    for i in range(2):
        total += i * 211
    for i in range(3):
        total += i * 212
    for i in range(4):
        total += i * 213
    for i in range(5):
        total += i * 214
    for i in range(6):
        total += i * 215
    for i in range(7):
        total += i * 216
    for i in range(1):
        total += i * 217
    for i in range(2):
        total += i * 218
    for i in range(3):
        total += i * 219
    for i in range(4):
        total += i * 220
    for i in range(5):
        total += i * 221
    for i in range(6):
        total += i * 222
    for i in range(7):
        total += i * 223
    for i in range(1):
        total += i * 224
    for i in range(2):
        total += i * 225
    for i in range(3):
        total += i * 226
    for i in range(4):
        total += i * 227
    for i in range(5):
        total += i * 228
    for i in range(6):
        total += i * 229
    for i in range(7):
        total += i * 230
    for i in range(1):
        total += i * 231
    for i in range(2):
        total += i * 232
    for i in range(3):
        total += i * 233
    for i in range(4):
        total += i * 234
    for i in range(5):
        total += i * 235
    for i in range(6):
        total += i * 236
    for i in range(7):
        total += i * 237
    for i in range(1):
        total += i * 238
    for i in range(2):
        total += i * 239
    for i in range(3):
        total += i * 240
    for i in range(4):
        total += i * 241
    for i in range(5):
        total += i * 242
    for i in range(6):
        total += i * 243
    for i in range(7):
        total += i * 244
    for i in range(1):
        total += i * 245
    for i in range(2):
        total += i * 246
    for i in range(3):
        total += i * 247
    for i in range(4):
        total += i * 248
    for i in range(5):
        total += i * 249
    for i in range(6):
        total += i * 250
    for i in range(7):
        total += i * 251
    for i in range(1):
        total += i * 252
    for i in range(2):
        total += i * 253
    for i in range(3):
        total += i * 254
    for i in range(4):
        total += i * 255
    for i in range(5):
        total += i * 256
    for i in range(6):
        total += i * 257
    for i in range(7):
        total += i * 258
    for i in range(1):
        total += i * 259
    for i in range(2):
        total += i * 260
    for i in range(3):
        total += i * 261
    for i in range(4):
        total += i * 262
    for i in range(5):
        total += i * 263
    for i in range(6):
        total += i * 264
    for i in range(7):
        total += i * 265
    for i in range(1):
        total += i * 266
    for i in range(2):
        total += i * 267
    for i in range(3):
        total += i * 268
    for i in range(4):
        total += i * 269
    for i in range(5):
        total += i * 270
    for i in range(6):
        total += i * 271
    for i in range(7):
        total += i * 272
    for i in range(1):
        total += i * 273
    for i in range(2):
        total += i * 274
    for i in range(3):
        total += i * 275
    for i in range(4):
        total += i * 276
    for i in range(5):
        total += i * 277
    for i in range(6):
        total += i * 278
    for i in range(7):
        total += i * 279
    for i in range(1):
        total += i * 280
    for i in range(2):
        total += i * 281
    for i in range(3):
        total += i * 282
    for i in range(4):
        total += i * 283
    for i in range(5):
        total += i * 284
    for i in range(6):
        total += i * 285
    for i in range(7):
        total += i * 286
    for i in range(1):
        total += i * 287
    for i in range(2):
        total += i * 288
    for i in range(3):
        total += i * 289
    for i in range(4):
        total += i * 290
    for i in range(5):
        total += i * 291
    for i in range(6):
        total += i * 292
    for i in range(7):
        total += i * 293
    for i in range(1):
        total += i * 294
    for i in range(2):
        total += i * 295
    for i in range(3):
        total += i * 296
    for i in range(4):
        total += i * 297
    for i in range(5):
        total += i * 298
    for i in range(6):
        total += i * 299
    return [make_part("box", 0.1 + total / 1e7, 0.1, 0.1, 0.0, 0.0, 0.0)]
