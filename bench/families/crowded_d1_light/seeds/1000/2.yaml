environment:
  min: [0, 0]
  max: [233.75, 233.75]
  obstacles:
    - type: box
      center: [27.5, 92.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.9, 221.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.7, 102.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [87, 82.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.38, 82.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.1, 106.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [122.11, 176.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.74, 176.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.32, 37.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.16, 22.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [61.92, 47.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.36, 111.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.02, 51.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.89, 102.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.23, 47.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.21, 186.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.84, 102.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.41, 116.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.52, 156.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.66, 186.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.09, 67.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.43, 102.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.29, 116.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.33, 226.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.86, 166.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.22, 42.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.71, 107.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.52, 126.8]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.46, 32.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.2, 186.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.72, 67.04]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.52, 22.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.5, 211.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.15, 76.88]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.64, 87.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.29, 71.83]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.56, 206.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.11, 201.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.12, 32.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.64, 181.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.41, 22.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.62, 92.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.51, 96.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.69, 57.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.4, 12.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.82, 27.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.43, 47.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.47, 92.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.98, 151.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.18, 196.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.18, 156.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.79, 77.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.83, 67.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.63, 22.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.27, 151.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.17, 67.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.62, 67.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.57, 117.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [147, 112.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.94, 96.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.11, 156.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.32, 161.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.66, 151.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.92, 116.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.08, 32.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.09, 146.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.49, 62.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.49, 166.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.95, 76.83]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.96, 52.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.63, 82.07]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.52, 52.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.03, 2.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.47, 171.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.91, 96.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.6, 86.96]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.3, 47.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.81, 216.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.2, 166.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.15, 86.92]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.43, 97.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.99, 231.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.15, 17.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.41, 17.62]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.42, 126.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.52, 96.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.27, 41.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [76.91, 147]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.03, 111.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.35, 211.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.32, 221.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.79, 136.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.89, 161.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.35, 2.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [71.98, 91.8]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.53, 156.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.36, 206.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.92, 91.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.76, 127.04]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.1, 7.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.39, 37.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.04, 61.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.37, 47.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.39, 92.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.74, 131.62]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.39, 186.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.48, 62.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.63, 201.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.3, 106.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.42, 181.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.59, 211.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.22, 206.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.55, 72.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.41, 211.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.74, 56.96]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.14, 181.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.1, 91.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.4, 2.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.85, 116.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.59, 171.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.21, 186.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.32, 141.59]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.99, 66.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.19, 191.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.53, 116.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.67, 52]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.23, 91.85]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.72, 37.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.92, 22.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.99, 107.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.75, 27.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.56, 211.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.61, 201.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.94, 231.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.43, 122.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.78, 87.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.57, 67.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.45, 27.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.38, 211.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.47, 81.79]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.31, 221.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.7, 87]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.06, 96.92]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.21, 176.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.54, 171.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.17, 72.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.97, 132.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.44, 176.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.37, 181.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.41, 22.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.35, 146.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.54, 97.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.24, 22.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.26, 136.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.43, 76.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.97, 116.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.55, 191.2]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.37, 131.88]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.35, 7.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.1, 216.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.32, 206.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.54, 161.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.47, 91.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.3, 76.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.9, 221.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.25, 32.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.59, 122.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.57, 47.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.5, 171.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.26, 42.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.57, 32.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [46.98, 32.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.44, 2.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.17, 62.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.3, 7.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.59, 27.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.63, 27.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.76, 216.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.38, 161.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.28, 22.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.49, 146.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.25, 201.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.18, 42.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.89, 112.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.08, 151.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.67, 57.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.03, 7.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.3, 96.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.99, 126.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.49, 91.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.13, 87.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.01, 37.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [137, 156.92]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.13, 51.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.59, 51.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.63, 62.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.05, 151.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.31, 102.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.98, 32.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.73, 231.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.97, 216.59]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.22, 7.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.4, 42.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.65, 211.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.72, 141.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.67, 22.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.19, 141.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.81, 37.03]
      size: [2.999014, 2.999014]
    - type: box
      center: [117.06, 32.2]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.74, 221.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.61, 131.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.11, 216.2]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.09, 82.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.6, 47.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.06, 226.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.52, 106.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.01, 201.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.11, 211.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.03, 87.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.33, 22.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.43, 32.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.76, 141.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.22, 181.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.28, 2.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.28, 131.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.41, 47.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.71, 156.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.01, 141.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.55, 77.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.95, 76.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.12, 7.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.95, 42.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.08, 107.07]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.47, 102.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.4, 221.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.26, 57.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.02, 12.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.12, 2.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.81, 101.7]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.35, 122.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.42, 52.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.23, 181.8]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.16, 151.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.13, 221.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.08, 196.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.15, 111.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.48, 226.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.47, 92.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.07, 87.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.66, 226.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.03, 52.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.41, 82.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.61, 121.8]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.9, 62.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.9, 96.9]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.62, 146.85]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.67, 87.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.45, 216.62]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.43, 191.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.74, 7.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.87, 161.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.65, 216.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.49, 77.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.77, 156.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.38, 186.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.39, 166.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.57, 91.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.56, 131.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.79, 226.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.79, 106.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.68, 216.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.16, 32.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.92, 67.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.79, 77.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.57, 111.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.35, 117.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.17, 106.83]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.49, 57.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.26, 231.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.13, 7.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.92, 221.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.65, 176.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.95, 72.12]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.14, 27.59]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.07, 111.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.22, 2.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.33, 27.62]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.51, 176.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.78, 97.04]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.74, 72.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.34, 12.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.45, 231.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.95, 186.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.9, 161.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.65, 161.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.36, 176.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.95, 12.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.91, 171.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.57, 87.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.82, 72.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.64, 111.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.59, 77.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.18, 62.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.42, 42.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.47, 111.85]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.26, 81.9]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.29, 52.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.07, 201.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.5, 201.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.68, 27.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.17, 141.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.6, 121.76]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.7, 101.96]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.53, 17.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.65, 211.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.4, 32.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.18, 51.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.21, 136.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.82, 22.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.87, 166.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.39, 201.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.9, 126.79]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.94, 206.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.84, 2.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.62, 131.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.56, 201.2]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.03, 221.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.58, 22.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.87, 166.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.25, 181.79]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.12, 136.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.11, 221.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.47, 156.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.33, 161.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.97, 37.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.52, 67.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.97, 72.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.63, 52.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.78, 37.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.71, 216.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.17, 37.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.71, 22.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.69, 116.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.82, 131.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.25, 131.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.52, 101.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.08, 116.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.08, 146.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.26, 111.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.74, 57.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.16, 126.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.34, 2.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.42, 37.12]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.57, 72.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.8, 231.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.18, 2.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.97, 32.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.85, 211.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.15, 87.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.14, 156.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.94, 56.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.7, 191.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.3, 22.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.23, 106.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.66, 151.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.04, 67.07]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.08, 12.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [66.88, 211.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.08, 82.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.21, 57.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.59, 126.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.37, 12.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.51, 116.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.77, 27.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.04, 216.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.5, 151.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.14, 181.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.55, 151.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.28, 201.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.61, 191.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.36, 22.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.66, 102.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.65, 22.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.1, 62.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.07, 146.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.05, 156.9]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.9, 206.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.12, 126.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [122.09, 32.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.19, 2.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.61, 136.88]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.35, 2.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.46, 201.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.49, 22.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.57, 66.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.45, 146.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.16, 191.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.53, 231.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.76, 7.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.28, 62.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [66.94, 141.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.78, 7.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.73, 97.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.95, 191.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.58, 22.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.87, 47.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.25, 101.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.28, 37.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.09, 211.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.57, 7.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.09, 151.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.52, 7.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.52, 62.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.81, 176.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.94, 136.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.84, 171.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.36, 106.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.1, 206.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.19, 82.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.27, 77.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.45, 22.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.29, 191.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.59, 37.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.61, 226.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.67, 67.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.44, 127.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.82, 191.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.38, 151.85]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.53, 126.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.16, 206.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.22, 171.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.18, 106.89]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.87, 161.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.77, 27.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.52, 146.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.97, 211.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.01, 102.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.75, 136.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.01, 76.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.53, 221.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.64, 52.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.49, 7.7]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.43, 17.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.22, 47.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.58, 62.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.77, 87.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.7, 47.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.34, 106.79]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.95, 96.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.47, 151.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.76, 221.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.51, 66.92]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.26, 37.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.59, 102.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.33, 221.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.03, 117.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.46, 196.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.08, 41.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.16, 221.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.66, 96.89]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.3, 181.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.63, 176.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.98, 62.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.49, 231.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.49, 12.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.58, 126.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.13, 196.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.54, 131.79]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.54, 112.06]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.65, 86.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.52, 106.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.62, 106.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.74, 216.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.48, 166.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.68, 61.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.85, 81.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.32, 86.83]
      size: [2.999014, 2.999014]
    - type: box
      center: [61.95, 81.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.61, 186.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.5, 116.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.78, 56.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [132.07, 61.9]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.14, 146.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.91, 42.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.21, 191.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.13, 171.54]
      size: [2.999014, 2.999014]
robots:
  - type: unicycle_first_order_0_sphere
    start: [48.988656331557195, 195.30043705254926, -1.226178262761892]
    goal: [191.07255443079356, 230.75189003272354, 0.7667528532617589]
  - type: unicycle_first_order_0_sphere
    start: [35.31651187479477, 223.91057328537568, 2.4314897166976905]
    goal: [183.02394442945297, 68.22477321166143, -0.8672391378864699]
  - type: unicycle_first_order_0_sphere
    start: [46.64644709771537, 19.33362114523568, 2.28105117981612]
    goal: [217.71406933668925, 106.88906078882681, 0.2466221775254236]
  - type: unicycle_first_order_0_sphere
    start: [68.23720217109933, 23.348687787668858, 0.43179523291262045]
    goal: [170.20434594560146, 232.7297371159487, 1.1348115823992888]
  - type: unicycle_first_order_0_sphere
    start: [68.80521256287226, 124.49633041327603, -1.6661121807498513]
    goal: [21.023212908318698, 209.05254812110843, -2.1501061280283276]
  - type: unicycle_first_order_0_sphere
    start: [160.8538681074546, 37.00033192644719, 2.7636942617965534]
    goal: [108.5616060430599, 5.1924564909676265, -1.424426524628924]
  - type: unicycle_first_order_0_sphere
    start: [143.69153417137557, 191.41513495668764, 3.1363702275131207]
    goal: [123.67844079656052, 169.7123363248455, -0.6818609408309113]
  - type: unicycle_first_order_0_sphere
    start: [202.64313703130463, 56.14085368762108, -1.1960055386248905]
    goal: [3.3508815441629265, 165.63988286587843, -0.84095189780902]
  - type: unicycle_first_order_0_sphere
    start: [206.5384284403286, 39.796709118572934, 2.7279743905091474]
    goal: [222.08959652885426, 208.4857678182147, -1.643225598282892]
  - type: unicycle_first_order_0_sphere
    start: [131.89089610671886, 117.46028532346159, 3.019258654343596]
    goal: [128.08221991138177, 100.8399314012759, -0.2373460544794601]
  - type: unicycle_first_order_0_sphere
    start: [97.8953465696216, 129.57387444635532, 1.5971956686162923]
    goal: [176.33020973526772, 160.63001617637417, -1.2637241554732361]
  - type: unicycle_first_order_0_sphere
    start: [116.29245263133681, 60.53411376455482, -2.663930471413255]
    goal: [225.78038701949384, 98.97499379006364, -2.7868508977051696]
  - type: unicycle_first_order_0_sphere
    start: [168.3089285222142, 122.43992056458762, -1.0486713459962052]
    goal: [103.522759472711, 128.38993756113092, -2.9390178383414]
  - type: unicycle_first_order_0_sphere
    start: [187.40114572933786, 40.41492856427144, -0.9419960526786464]
    goal: [77.93934158984578, 164.882842094407, -0.23979308853689885]
  - type: unicycle_first_order_0_sphere
    start: [117.24366300565546, 17.121722279510866, -1.527563579798153]
    goal: [170.50932720728576, 33.872688873843316, -2.6012334641918957]
  - type: unicycle_first_order_0_sphere
    start: [215.02958329578607, 232.4874284725856, -0.10111101246452892]
    goal: [81.38209021850848, 54.233228279367694, -2.773883015020265]
  - type: unicycle_first_order_0_sphere
    start: [143.6646723448807, 147.99397860473078, -0.34371781840901683]
    goal: [184.18287949339418, 163.58348156058116, 0.43050757190084177]
  - type: unicycle_first_order_0_sphere
    start: [222.91534160181627, 193.82835412502183, 1.4725476350927487]
    goal: [102.81498083163923, 12.257829324106442, 1.4137943490259257]
  - type: unicycle_first_order_0_sphere
    start: [70.66562442412682, 145.85635019106405, 0.8451370055495837]
    goal: [67.11976278449552, 175.62664740508978, 2.947006399984046]
  - type: unicycle_first_order_0_sphere
    start: [184.08562622592765, 175.1150205879899, -2.6131435974495707]
    goal: [25.540900159340936, 129.6743900862534, -0.698969533630867]
  - type: unicycle_first_order_0_sphere
    start: [44.86112789830555, 171.13974076759607, 1.6099470456730733]
    goal: [99.71456757367372, 224.37593463358797, 2.1358648211516176]
  - type: unicycle_first_order_0_sphere
    start: [164.21484937412365, 73.5688372769342, -3.1132536671186224]
    goal: [134.04963046475302, 114.3739150896852, -1.7712456008379867]
  - type: unicycle_first_order_0_sphere
    start: [17.44586409554786, 191.26897978029436, -1.7660471343278765]
    goal: [67.87376651118967, 105.32392228221848, 1.745853783678907]
  - type: unicycle_first_order_0_sphere
    start: [132.47756744995752, 118.5018200540944, -0.7629499521024248]
    goal: [63.70360151769056, 67.4705952516504, -1.5332564374445667]
  - type: unicycle_first_order_0_sphere
    start: [119.87386776966957, 75.81270022761538, -1.1843856751359045]
    goal: [221.66783613749166, 63.45134919219726, 1.375677492206064]
  - type: unicycle_first_order_0_sphere
    start: [59.36698009381584, 193.1880602561531, -1.096151941027372]
    goal: [164.5071428323848, 39.803094971221434, 2.2943183666873903]
  - type: unicycle_first_order_0_sphere
    start: [230.07706246710276, 11.998662471505105, 2.5763403910413567]
    goal: [172.9966144493506, 166.0469517104955, 0.4664085829523601]
  - type: unicycle_first_order_0_sphere
    start: [36.06311766665744, 208.94398643954284, -1.796529237317464]
    goal: [114.21875394293129, 113.67556332569545, -2.378013832181464]
  - type: unicycle_first_order_0_sphere
    start: [157.56341733998278, 109.54758359513477, -2.3002374590207255]
    goal: [81.77419462153641, 157.25074033383365, 3.128050932662977]
  - type: unicycle_first_order_0_sphere
    start: [116.81487694737538, 224.83868268420738, 1.641033061819618]
    goal: [17.675298334017725, 25.079664316998347, 0.19386315182487213]
  - type: unicycle_first_order_0_sphere
    start: [132.98101931038903, 56.54357277406064, 0.27482612254680694]
    goal: [92.82728184637674, 35.588442749148854, 1.7298840186612452]
  - type: unicycle_first_order_0_sphere
    start: [73.55693559632009, 54.11455235964519, -2.802841651971975]
    goal: [199.6220264840722, 26.735223675330804, -1.5662983727230764]
  - type: unicycle_first_order_0_sphere
    start: [215.5994399478699, 12.62209366350797, 1.1899409271037262]
    goal: [228.74402717322155, 219.95818269885092, -0.7111373554910743]
  - type: unicycle_first_order_0_sphere
    start: [174.35494203567774, 214.5166342706873, 0.542480489306667]
    goal: [160.73903440225817, 84.38257044341717, 0.4487222496608414]
  - type: unicycle_first_order_0_sphere
    start: [100.48110959298518, 145.8734127598217, -1.3050531865926431]
    goal: [65.22748174050271, 39.31327727575606, 0.3306762908991754]
  - type: unicycle_first_order_0_sphere
    start: [185.659571449882, 160.3286515563724, 2.9391201031184444]
    goal: [230.8264549426337, 30.774009612891174, -1.4975413400913307]
  - type: unicycle_first_order_0_sphere
    start: [112.54115280906797, 134.0293911315692, 0.6386012856751302]
    goal: [148.00872905787264, 75.48368344745549, -2.959918173727885]
  - type: unicycle_first_order_0_sphere
    start: [186.0315016310077, 147.82231860090852, -2.072150353881439]
    goal: [32.004704885390126, 110.08888493524094, -1.9333326532066484]
  - type: unicycle_first_order_0_sphere
    start: [199.10297243021913, 147.80705860807038, 2.739824257663206]
    goal: [34.358589427056124, 217.42083915600347, -0.20167826683820422]
  - type: unicycle_first_order_0_sphere
    start: [189.71936061551318, 78.25962914575126, -1.7973837622610884]
    goal: [155.59489635226876, 158.75159170022252, 3.115481223008647]
  - type: unicycle_first_order_0_sphere
    start: [213.2431101009149, 19.139298134657373, -0.8980340451200566]
    goal: [148.32062791588135, 44.54166160556361, 1.8396560480800774]
  - type: unicycle_first_order_0_sphere
    start: [19.815909461896723, 14.200959868535156, 0.5278934618247888]
    goal: [135.7079049990473, 142.44292497798736, -1.0746443395857055]
  - type: unicycle_first_order_0_sphere
    start: [126.23879267578057, 206.82548702729287, -1.2202921467580772]
    goal: [181.84082512819987, 125.23657031647491, -1.6597567987611854]
  - type: unicycle_first_order_0_sphere
    start: [105.00457465069519, 141.90997225478458, -2.9698500281053026]
    goal: [165.12214012800084, 29.698436366565804, -3.0702356448046286]
  - type: unicycle_first_order_0_sphere
    start: [228.37018721849964, 140.81430381385806, -1.7962700307076132]
    goal: [139.5340305787397, 185.35053534583193, 0.07872892892959449]
  - type: unicycle_first_order_0_sphere
    start: [110.08066506536689, 93.86738560308872, 2.5298239158169293]
    goal: [36.31554175990201, 12.955243764659512, -2.302516776380014]
  - type: unicycle_first_order_0_sphere
    start: [51.52328192365354, 10.200150615141986, -1.650773513094474]
    goal: [94.39877364259145, 27.98856061829178, 1.7832653035390287]
  - type: unicycle_first_order_0_sphere
    start: [108.77075856052831, 135.63290397055317, 0.08923402503261224]
    goal: [142.8118627391688, 205.68195465608005, -1.7256630038905556]
  - type: unicycle_first_order_0_sphere
    start: [152.59792398608823, 155.43710884528838, 2.993062744145041]
    goal: [126.72306041501342, 213.9910727097081, -0.17886272027409333]
  - type: unicycle_first_order_0_sphere
    start: [79.42774712036747, 172.77389155711504, 0.9677056022577917]
    goal: [164.27483081588284, 86.2306772366124, 1.2696609414891205]
  - type: unicycle_first_order_0_sphere
    start: [161.50992738722312, 229.56055166108405, 0.44122713973531624]
    goal: [168.71926781060685, 203.34648833706348, -0.7263386793863376]
  - type: unicycle_first_order_0_sphere
    start: [39.062001910062534, 229.6809471882774, -0.10909600673462938]
    goal: [31.849766016043958, 161.8473792272876, -0.8352180875882289]
  - type: unicycle_first_order_0_sphere
    start: [59.87324861393169, 182.5298766787165, 0.3787092550368958]
    goal: [133.59623387963418, 206.82866432814617, 2.909571681453307]
  - type: unicycle_first_order_0_sphere
    start: [202.0642290654903, 68.46615831076078, -0.7721289317356805]
    goal: [81.79844837324902, 108.18144284842185, 0.6921196842299162]
  - type: unicycle_first_order_0_sphere
    start: [35.539644001787316, 176.596474407825, -1.8910110213035187]
    goal: [71.05548202969239, 184.63275165745847, -1.923478003756035]
  - type: unicycle_first_order_0_sphere
    start: [102.07269090791901, 168.4182454914601, -1.5030444235867153]
    goal: [70.07220730045182, 124.89460782460829, 0.08240124505504731]
  - type: unicycle_first_order_0_sphere
    start: [0.8924151754855211, 32.594402611090835, -1.1010533118468935]
    goal: [139.149595796536, 89.59498400798013, 0.3197602178857468]
  - type: unicycle_first_order_0_sphere
    start: [40.651608140109246, 23.358518171526445, 2.4075105875656293]
    goal: [85.62467418177623, 70.29017459201455, -0.5795958911184709]
  - type: unicycle_first_order_0_sphere
    start: [166.3408988455686, 163.74476457454352, -2.9793270815612973]
    goal: [187.25841153747467, 175.14512955463894, -2.357578730719232]
  - type: unicycle_first_order_0_sphere
    start: [39.19113923242986, 156.45255290859828, -2.529868428761614]
    goal: [160.9275564742967, 6.585918932430915, 2.5548440970836683]
  - type: unicycle_first_order_0_sphere
    start: [113.35017663935798, 133.01357150484102, 0.6936709054270573]
    goal: [130.7712402838254, 132.85280307298524, -0.41991982277423645]
  - type: unicycle_first_order_0_sphere
    start: [97.27397688193912, 200.93216246693223, -3.088379971928103]
    goal: [117.85592104528473, 69.87896275872835, 2.325664073278971]
  - type: unicycle_first_order_0_sphere
    start: [196.5139990020384, 12.934549963679856, -0.9458389868472379]
    goal: [53.4692360452967, 116.75809375865525, -2.7583398216336725]
  - type: unicycle_first_order_0_sphere
    start: [182.37054962550204, 175.5566443002214, -2.5830069225356644]
    goal: [110.4746347531209, 172.38834791881612, -2.1412133493498637]
  - type: unicycle_first_order_0_sphere
    start: [52.249984555943875, 182.1444131557854, 0.17910094545832278]
    goal: [104.56824827332294, 142.791954566606, 2.541720064905803]
  - type: unicycle_first_order_0_sphere
    start: [213.62637284171433, 14.464764098060199, -2.392249899872235]
    goal: [146.7593217143063, 59.34769049029088, 1.8810567339400288]
  - type: unicycle_first_order_0_sphere
    start: [123.3875566375314, 134.3894820427346, 1.4811169723261175]
    goal: [124.36831630965486, 2.7944800795412927, 2.2188772546411757]
  - type: unicycle_first_order_0_sphere
    start: [86.38827672754692, 219.0546505264626, -1.05627957978919]
    goal: [83.205620657058, 101.9998183287274, -1.4211557017761574]
  - type: unicycle_first_order_0_sphere
    start: [231.03180773875786, 40.71869861234826, -1.5945784837253179]
    goal: [36.00110865313778, 228.73862257660244, -0.531072006969747]
  - type: unicycle_first_order_0_sphere
    start: [24.516457999345572, 11.758296375176116, 2.795347231338786]
    goal: [45.767321564836664, 79.43161046918871, 0.8075597256328382]
  - type: unicycle_first_order_0_sphere
    start: [151.8120463766657, 58.7211395312943, -1.9715856566260945]
    goal: [103.57024227834646, 42.14271391928285, 0.16666381924193496]
  - type: unicycle_first_order_0_sphere
    start: [133.16874133432484, 14.964117188723545, 2.4238819972645054]
    goal: [5.465317989503773, 90.35514577987627, -2.5931415260933735]
  - type: unicycle_first_order_0_sphere
    start: [156.87352304726303, 75.99106864538597, -2.851768299335339]
    goal: [197.70857518566854, 148.13753546388983, 1.4314473448610796]
  - type: unicycle_first_order_0_sphere
    start: [83.34368128035291, 114.42953590618873, 1.6508299505438027]
    goal: [87.52451178208605, 203.8484825905587, 2.096597081970894]
  - type: unicycle_first_order_0_sphere
    start: [217.22041721703522, 14.229825909533735, -2.6667202924746074]
    goal: [58.152714307708244, 99.81982133073784, -2.07900405532331]
  - type: unicycle_first_order_0_sphere
    start: [141.7426250545626, 92.19326832354504, 0.31139790918087584]
    goal: [63.30648923787513, 123.97174626699046, -1.1987211654691878]
  - type: unicycle_first_order_0_sphere
    start: [43.37858555354184, 199.12025546855517, -2.035171205080987]
    goal: [138.30848550585787, 223.855308773581, 0.2891633071452606]
  - type: unicycle_first_order_0_sphere
    start: [23.897084254718834, 194.30965713598107, 1.2019531465126079]
    goal: [180.63101263597116, 213.2155192839734, -2.817806334125745]
  - type: unicycle_first_order_0_sphere
    start: [72.56920296179456, 123.68038716593804, 0.1855132688965173]
    goal: [220.72154957697742, 106.0172071110837, 0.252596146546622]
  - type: unicycle_first_order_0_sphere
    start: [93.92933542923939, 208.6631697848802, 2.73863071226649]
    goal: [223.35422829852865, 1.1277663909288442, 2.929367703033848]
  - type: unicycle_first_order_0_sphere
    start: [29.27256124694601, 71.6643087797728, -2.1389532807261435]
    goal: [93.3649893755764, 60.8850001207047, -0.09142836386646414]
  - type: unicycle_first_order_0_sphere
    start: [27.837980001694078, 62.42310895097882, 0.85326164029303]
    goal: [16.131306364038675, 145.7703164484553, -0.15778914664678378]
  - type: unicycle_first_order_0_sphere
    start: [154.3782635221454, 183.66620552412985, 2.7796636311176135]
    goal: [51.03122929096581, 121.09894902717296, 0.8666027858604197]
  - type: unicycle_first_order_0_sphere
    start: [182.2956833256056, 125.41154511322361, -0.9117647014222414]
    goal: [18.67648324609116, 192.50839388878745, 1.9374176678327188]
  - type: unicycle_first_order_0_sphere
    start: [145.64679992965293, 11.501826320986083, 0.6195043585116848]
    goal: [45.44429477372672, 210.68489725683318, -1.4318931439163995]
  - type: unicycle_first_order_0_sphere
    start: [186.3387934501621, 107.09400337150133, 3.134850455608693]
    goal: [28.755310287405177, 82.69677963439504, -2.338299152894613]
  - type: unicycle_first_order_0_sphere
    start: [144.1902319647911, 177.06412943278738, -0.4035565083804924]
    goal: [31.36490218009605, 151.1292290429239, -0.25209714731091815]
  - type: unicycle_first_order_0_sphere
    start: [179.83362999479937, 227.79797405921147, -2.008124139562432]
    goal: [115.88568843619765, 49.38907770532534, 2.357387805681573]
  - type: unicycle_first_order_0_sphere
    start: [107.38579238188603, 208.71148125813122, 2.63964584460191]
    goal: [137.44966826868972, 115.67972162775123, 2.4885568375770095]
  - type: unicycle_first_order_0_sphere
    start: [220.1393034740829, 202.16760717124714, 3.1231495365418693]
    goal: [169.34757128617574, 42.246686364296856, -1.033834244246759]
  - type: unicycle_first_order_0_sphere
    start: [73.47069488124407, 213.3396662107802, -1.6001182794954287]
    goal: [157.17401834544134, 167.33307676379167, 0.9434383800560955]
  - type: unicycle_first_order_0_sphere
    start: [33.74418654036294, 133.51406480357952, -2.4563844808268755]
    goal: [156.93637031048243, 15.426700660766594, -0.678353634211549]
  - type: unicycle_first_order_0_sphere
    start: [120.55309408232502, 124.54927924095533, -0.8057416321288997]
    goal: [202.11044507060225, 67.03023574480835, 1.969710856537624]
  - type: unicycle_first_order_0_sphere
    start: [202.51697904149088, 183.37580113321187, -2.964425316128736]
    goal: [182.58316395444092, 21.942987163110253, 2.5072080704173594]
  - type: unicycle_first_order_0_sphere
    start: [77.35431425957135, 73.69936741326337, 2.1043621154753396]
    goal: [172.69759214336472, 155.99374522159135, -2.1026313517382302]
  - type: unicycle_first_order_0_sphere
    start: [129.02735760166757, 79.05429275018967, 2.4425022528333127]
    goal: [165.15388122541717, 155.81995702053777, 3.1137800004184593]
  - type: unicycle_first_order_0_sphere
    start: [15.569647014764943, 129.48066326649007, 2.3388956307780973]
    goal: [85.01444658712354, 188.81965199223808, -0.19019225224950187]
  - type: unicycle_first_order_0_sphere
    start: [6.670210209128053, 183.48268125345328, -0.6644250379575709]
    goal: [196.77343556413882, 89.75164962436305, 0.4913141449841474]
  - type: unicycle_first_order_0_sphere
    start: [38.16692610713831, 160.78958437304473, -1.2256012409316426]
    goal: [100.0965183620236, 130.42499236817443, -0.05579167066757407]
  - type: unicycle_first_order_0_sphere
    start: [188.92268859101958, 97.31439827175062, 0.993944483098554]
    goal: [67.06685312137256, 100.91169511508338, 1.203005150660477]
  - type: unicycle_first_order_0_sphere
    start: [219.13211177339454, 195.34552241776237, 2.955392251098224]
    goal: [152.31513597767196, 149.47133985132797, -0.8417667090660004]
  - type: unicycle_first_order_0_sphere
    start: [203.1129672972125, 82.8177501085679, -2.319542158033504]
    goal: [16.93370894648209, 2.402636095166073, -2.345531207157479]
  - type: unicycle_first_order_0_sphere
    start: [218.83349967388205, 52.41160415420021, 1.1576849383524364]
    goal: [155.2554871550408, 86.2731504682239, 0.06597384135382978]
  - type: unicycle_first_order_0_sphere
    start: [45.14014084758395, 82.72944776873545, -0.9405505758918578]
    goal: [220.54551030203223, 130.22051181826237, 1.6745054803117227]
  - type: unicycle_first_order_0_sphere
    start: [70.47870513118501, 165.61765901936272, -0.36558948401963054]
    goal: [80.11577415654044, 46.359761619562114, 1.6508779350273226]
  - type: unicycle_first_order_0_sphere
    start: [194.02369727232477, 102.43585247257948, -3.0493888127492204]
    goal: [191.08342196533434, 90.4300312108982, 2.8522777114472877]
  - type: unicycle_first_order_0_sphere
    start: [14.774462659837681, 217.48106014540127, -2.139827849109972]
    goal: [68.1918792055215, 137.57749095815035, -1.6837761210871791]
  - type: unicycle_first_order_0_sphere
    start: [104.33871575952318, 144.2442665706096, 0.3788092967532606]
    goal: [218.9861354864988, 222.07925509711595, 2.2703552185214235]
  - type: unicycle_first_order_0_sphere
    start: [42.88138527544819, 6.469934533376913, -1.0935912417565765]
    goal: [172.40758250279472, 130.60974056321433, -0.5781271975199513]
  - type: unicycle_first_order_0_sphere
    start: [113.09589118818242, 210.88755543363573, -1.0024001902507145]
    goal: [185.737108283992, 40.42473774985271, 0.6778346036346976]
  - type: unicycle_first_order_0_sphere
    start: [108.75486457076705, 211.767332854241, -2.4668284652712034]
    goal: [94.4144015387415, 117.85873114525923, -0.8025912765779077]
  - type: unicycle_first_order_0_sphere
    start: [175.57196395264916, 24.74902532479859, 0.7305732704135428]
    goal: [102.76495384965027, 192.55212394338804, 2.5608477904928684]
  - type: unicycle_first_order_0_sphere
    start: [49.209497160942114, 123.27712645237271, -1.9872967899678131]
    goal: [177.91322523244594, 166.41773543036763, -1.6715138893249695]
  - type: unicycle_first_order_0_sphere
    start: [145.43525581884703, 151.13296051645264, -1.9645863338729337]
    goal: [89.83385937846137, 87.1824077810939, -1.3609040421279075]
  - type: unicycle_first_order_0_sphere
    start: [24.821168025308268, 8.397095892437317, 2.5542940246904315]
    goal: [38.44024105381836, 21.797428515751808, 1.5005536098921004]
  - type: unicycle_first_order_0_sphere
    start: [101.0188164638883, 212.9784993231638, 1.2676487535657293]
    goal: [91.91674735755416, 60.96012867197194, -3.0379472409145287]
  - type: unicycle_first_order_0_sphere
    start: [24.43775246261125, 226.7868023559623, -0.42439406783625033]
    goal: [192.22416466960746, 190.9189084781618, -1.9741709225957185]
  - type: unicycle_first_order_0_sphere
    start: [208.81386199668475, 63.938026751382864, -0.5125859008621552]
    goal: [49.84508834860594, 193.17828852956717, -0.7748208503501539]
  - type: unicycle_first_order_0_sphere
    start: [193.69347572751875, 8.681185116553339, -0.14425521117590367]
    goal: [12.731792299110365, 228.95483667922755, -2.2552926229304098]
  - type: unicycle_first_order_0_sphere
    start: [74.46283619072516, 106.42573400550282, -2.6726093479225685]
    goal: [159.04628214237152, 135.28945556059355, -1.3760622559886244]
  - type: unicycle_first_order_0_sphere
    start: [199.01914630250485, 151.56944397413855, -0.6912401400631314]
    goal: [32.387435416873146, 35.12471942758795, -2.284699794510499]
  - type: unicycle_first_order_0_sphere
    start: [109.24692156423941, 195.49995000763252, 1.3463270047360094]
    goal: [107.54329233733414, 39.29803985443797, -0.7382476488182435]
  - type: unicycle_first_order_0_sphere
    start: [204.84115781365134, 167.2612576161947, -2.2512197026739393]
    goal: [32.95327464515534, 141.18265750562034, 0.4826891973154215]
  - type: unicycle_first_order_0_sphere
    start: [25.173529977457065, 122.3440238809262, -1.8437819603530248]
    goal: [219.52231898837584, 94.88411400047839, 2.204185252295642]
  - type: unicycle_first_order_0_sphere
    start: [220.0562478465388, 4.733844368514947, -2.8866582102155403]
    goal: [30.225947829070034, 158.1220413546654, -2.611954938337615]
  - type: unicycle_first_order_0_sphere
    start: [122.12026418489017, 94.58619515529264, 0.7830652826155737]
    goal: [17.58050239095515, 45.84120801210639, -0.8993627479818076]
  - type: unicycle_first_order_0_sphere
    start: [26.65867633561949, 136.02117478740493, 1.694991735114896]
    goal: [179.15182719859462, 172.92039751188983, 1.4772477072466907]
  - type: unicycle_first_order_0_sphere
    start: [91.81627082421383, 109.00667458596675, -2.7297773873258175]
    goal: [32.38894054805394, 59.068948878849426, 0.1735016214809182]
  - type: unicycle_first_order_0_sphere
    start: [113.70540065558221, 136.6697611199688, 2.0426865390014264]
    goal: [113.8644759706369, 228.93003136753663, 3.0480346100779556]
  - type: unicycle_first_order_0_sphere
    start: [133.51210150552373, 177.31466083399997, 1.7040313380273027]
    goal: [105.92905657332751, 38.05050236380906, -3.1289301191505046]
  - type: unicycle_first_order_0_sphere
    start: [128.23248170862925, 40.53613870772366, -0.7994813789017967]
    goal: [232.0796036615066, 105.4291347872943, -2.9871109031245195]
  - type: unicycle_first_order_0_sphere
    start: [123.7494398482059, 95.34764269152996, -0.9193222366740001]
    goal: [228.61367003115208, 66.5492279547952, -2.8541849291229417]
  - type: unicycle_first_order_0_sphere
    start: [148.80424680943216, 36.651723372415525, 2.103104693067629]
    goal: [26.034903606929415, 78.74154031209302, 1.5323487370172764]
  - type: unicycle_first_order_0_sphere
    start: [16.805482918079566, 223.49203177013902, 1.6880537043413657]
    goal: [21.57415568573212, 12.066437450990323, 2.9246041975328705]
  - type: unicycle_first_order_0_sphere
    start: [185.8135648364656, 173.87188138560816, 2.9774787673274314]
    goal: [60.92947616280388, 36.31596966238025, 2.030857201632588]
  - type: unicycle_first_order_0_sphere
    start: [4.083781592435539, 74.19465679219074, 0.2647864420822357]
    goal: [59.125108520132166, 78.5382047916609, -2.982484432100646]
  - type: unicycle_first_order_0_sphere
    start: [211.4360553822043, 175.81979433416188, 1.9280078763484108]
    goal: [110.10780360182225, 74.91331312014248, 2.2431725571612375]
  - type: unicycle_first_order_0_sphere
    start: [152.0353038168565, 217.1558728234129, -0.7311520026729612]
    goal: [155.16659459202842, 106.06098142744834, -1.7247661259234028]
  - type: unicycle_first_order_0_sphere
    start: [63.13524534230047, 128.91574731672276, 2.1765151160899663]
    goal: [71.96323908010787, 51.582218043124634, -2.5828085743341846]
  - type: unicycle_first_order_0_sphere
    start: [166.19363399754417, 74.56446635589654, 1.8624641663152621]
    goal: [14.355065762582395, 230.95801127836924, 0.1489927146605905]
  - type: unicycle_first_order_0_sphere
    start: [152.63765179495593, 93.57112450811621, -2.0027502473348306]
    goal: [153.4202265668276, 24.479394293010255, -1.6057816980812318]
  - type: unicycle_first_order_0_sphere
    start: [227.75659005750518, 95.2482360695678, 2.5691318844823225]
    goal: [12.156023854801953, 165.31393292206207, -2.762545981165689]
  - type: unicycle_first_order_0_sphere
    start: [33.31507043828138, 101.7217455125744, -1.3440111329777717]
    goal: [79.71959274745689, 102.19902402434761, -2.719744532800557]
  - type: unicycle_first_order_0_sphere
    start: [175.07701521389436, 117.9921397306857, -0.3207161585941698]
    goal: [197.8177326557971, 134.27875849607958, 0.16054247012217449]
  - type: unicycle_first_order_0_sphere
    start: [157.71828504861884, 1.1463196225164576, 1.3416674283937482]
    goal: [104.50649459798086, 15.63508761075627, 1.5326483643308233]
  - type: unicycle_first_order_0_sphere
    start: [106.837289007112, 133.27638596484664, -0.4940070604559299]
    goal: [148.17713417873927, 213.95716730094964, -1.242089181252164]
  - type: unicycle_first_order_0_sphere
    start: [86.85718897586247, 201.02577268207312, 3.0388773137065517]
    goal: [38.256059909832324, 174.32463843538514, 2.1882741176107317]
  - type: unicycle_first_order_0_sphere
    start: [121.77580312818061, 182.82604742697197, -2.665691370421871]
    goal: [8.038795575023725, 227.2905947877544, -2.2047664266895675]
  - type: unicycle_first_order_0_sphere
    start: [54.38367605579196, 214.98977164812982, -0.4282256148513972]
    goal: [123.93819475036838, 65.0303167478822, 2.0851975187474645]
  - type: unicycle_first_order_0_sphere
    start: [55.88907320631078, 140.03694281885083, -1.6674202781969685]
    goal: [25.842437980439303, 13.27636697350562, -2.4704634977818936]
  - type: unicycle_first_order_0_sphere
    start: [135.38805663040125, 119.0082897278903, -2.8970958176253436]
    goal: [57.76099267937016, 231.62991562929315, 1.9938232365017923]
  - type: unicycle_first_order_0_sphere
    start: [89.4893158390401, 85.07953018306353, 2.5046584340372346]
    goal: [10.240010479621198, 192.61705698085203, 1.423394520554786]
  - type: unicycle_first_order_0_sphere
    start: [172.48505593723672, 6.048051745738182, -1.5482674073134004]
    goal: [7.672666262834129, 149.67097143789897, -1.4812790780446006]
  - type: unicycle_first_order_0_sphere
    start: [103.01823777920413, 18.001341035001424, -3.112735216776128]
    goal: [230.8542997853476, 56.47358962504197, -0.6562448566466297]
  - type: unicycle_first_order_0_sphere
    start: [213.00510320578144, 45.74982486185789, -2.0179319760463983]
    goal: [10.064097175581967, 190.64999944520213, 2.69783833816346]
  - type: unicycle_first_order_0_sphere
    start: [65.98827740287958, 115.28254156124302, -2.6393031033245067]
    goal: [28.112139955197286, 8.923926735170774, -2.848481091697165]
  - type: unicycle_first_order_0_sphere
    start: [19.90703148547543, 220.3599981879787, -2.5203977183607753]
    goal: [45.13016377476374, 77.28624192662545, 2.9907154287132816]
  - type: unicycle_first_order_0_sphere
    start: [13.765484037537826, 67.38751222086947, 1.4551067155585669]
    goal: [65.33393403162565, 147.54209784424566, -3.0826295280603215]
  - type: unicycle_first_order_0_sphere
    start: [110.87700806469275, 152.97204128227796, -2.804875371061418]
    goal: [112.84773940607558, 156.32463038070864, -2.7393045859557485]
  - type: unicycle_first_order_0_sphere
    start: [105.79573528683014, 52.63284232663514, -2.5589322915853905]
    goal: [187.49782596480622, 42.576359433021736, -0.9628361618273322]
  - type: unicycle_first_order_0_sphere
    start: [107.01140876245671, 205.3895149006152, 2.998276701808842]
    goal: [104.7048296622211, 48.41848928986647, 0.05646284392093559]
  - type: unicycle_first_order_0_sphere
    start: [10.610732466811957, 207.5782964277439, -2.289888348231642]
    goal: [201.71504029284978, 121.04220746418298, 3.111129339645151]
  - type: unicycle_first_order_0_sphere
    start: [105.86273151371111, 74.49027026384225, -0.07890964205455075]
    goal: [162.69779676215035, 77.78053080150552, -1.9720224336062133]
  - type: unicycle_first_order_0_sphere
    start: [74.62239984798525, 161.11707973621714, 0.924990896148266]
    goal: [180.03212776115828, 28.505184593408593, 3.0341263832525476]
  - type: unicycle_first_order_0_sphere
    start: [28.574459383721603, 180.65032554405067, 1.2573082877472492]
    goal: [45.325618734876365, 152.15833241725116, 2.180175226019524]
  - type: unicycle_first_order_0_sphere
    start: [221.47850529315693, 78.69306399383917, -2.51632447148162]
    goal: [98.26904763216848, 118.79750059651509, -1.0037173147085356]
  - type: unicycle_first_order_0_sphere
    start: [35.620178677970756, 76.25041102122339, -3.088438230189392]
    goal: [102.73353010762064, 53.176266735709746, 0.8623816383296239]
  - type: unicycle_first_order_0_sphere
    start: [216.78282124687064, 172.72385843991975, 3.039295266157491]
    goal: [114.88169599918723, 18.11568004050239, -0.9382585161849923]
  - type: unicycle_first_order_0_sphere
    start: [115.3263778155631, 154.20799181714625, 2.0477754982022427]
    goal: [35.296613474004, 140.97551709640237, -1.9696280218633684]
  - type: unicycle_first_order_0_sphere
    start: [48.037003218751885, 209.39904939320027, -2.484850864348411]
    goal: [165.2816401053686, 136.850905723265, -3.0100041563357522]
  - type: unicycle_first_order_0_sphere
    start: [103.65118392402486, 61.979799592388446, -1.2366651022149193]
    goal: [148.42967363795938, 189.29931332616133, 2.90253214009331]
  - type: unicycle_first_order_0_sphere
    start: [56.20144870382323, 78.17557566169882, -2.949997303737036]
    goal: [173.0700823671412, 43.46325257369228, -2.803619577370482]
  - type: unicycle_first_order_0_sphere
    start: [205.25010778781504, 104.96332154041242, -1.8942039681881382]
    goal: [30.665962106632534, 232.77917008877344, 1.0136103243870407]
  - type: unicycle_first_order_0_sphere
    start: [43.37647715858329, 79.9777409956868, 1.0715640658686914]
    goal: [120.36960898690286, 131.95841878816063, -1.069039860858409]
  - type: unicycle_first_order_0_sphere
    start: [104.4441825070653, 205.5825742018279, 0.8527978779939884]
    goal: [117.99388694151718, 123.9299512704181, -1.1126315498587265]
  - type: unicycle_first_order_0_sphere
    start: [46.9065422628252, 164.2595988047224, 2.4673531484312132]
    goal: [148.6255276584492, 180.05868152627792, -1.12294121286003]
  - type: unicycle_first_order_0_sphere
    start: [200.31775677992138, 221.36511444479564, -1.8737361549734384]
    goal: [90.23784340103506, 62.76506959597005, -2.000215443497413]
  - type: unicycle_first_order_0_sphere
    start: [145.41955434837024, 74.05946242261159, -2.117820502099625]
    goal: [94.76398084124851, 144.18633616334853, 1.1518424168954704]
  - type: unicycle_first_order_0_sphere
    start: [37.51943752550852, 114.9604464280451, -2.701528860133805]
    goal: [188.81012260430748, 197.92334332848856, -1.0741517615992002]
  - type: unicycle_first_order_0_sphere
    start: [198.8839788662686, 142.23702834356837, 1.0754131339675599]
    goal: [87.62953940157999, 97.04882038397993, -0.5988633371335745]
  - type: unicycle_first_order_0_sphere
    start: [222.59708568084952, 40.771261899631064, -0.5026632775824353]
    goal: [51.61688272297374, 172.17742952559618, 0.02158942581243073]
  - type: unicycle_first_order_0_sphere
    start: [90.8729588863893, 105.2633047821579, 1.145705739777168]
    goal: [68.91408432395029, 17.211373138402244, -0.6288960791814815]
  - type: unicycle_first_order_0_sphere
    start: [218.96800199263615, 230.8727634075429, 2.335593324642339]
    goal: [26.925886880336268, 153.4524535428131, 0.8013097846843569]
  - type: unicycle_first_order_0_sphere
    start: [37.90319732925394, 102.3460710250106, -0.5079756438094991]
    goal: [133.90859448836326, 52.7439604919262, -0.7692993781554089]
  - type: unicycle_first_order_0_sphere
    start: [139.3268859382995, 44.607863916202675, 0.8521373377115644]
    goal: [176.19172654728746, 101.81361266349435, 0.6499515620602754]
  - type: unicycle_first_order_0_sphere
    start: [128.98231449265415, 204.24961132160826, 2.121300434217239]
    goal: [41.697347593029505, 202.38362652835264, -0.3322961094888992]
  - type: unicycle_first_order_0_sphere
    start: [140.57804647546092, 201.08266215772073, -2.3708484516154513]
    goal: [19.22965549606242, 39.72276979053273, 2.9526071057217456]
  - type: unicycle_first_order_0_sphere
    start: [68.90636391268627, 33.026424283645355, 0.6240377892105959]
    goal: [224.7492973656556, 64.88726075240221, 0.9304967342464359]
  - type: unicycle_first_order_0_sphere
    start: [225.625268157263, 25.593056368193064, -2.2879475781270413]
    goal: [228.38837901419888, 104.08452492442835, 0.22132373305017605]
  - type: unicycle_first_order_0_sphere
    start: [214.19809560762033, 102.90397903544412, -2.9346567408384505]
    goal: [83.52788716383445, 120.65264890377782, 1.3549623351306304]
  - type: unicycle_first_order_0_sphere
    start: [144.82552660412196, 42.12018973833638, -2.8557637409335954]
    goal: [108.63726223220789, 102.55805221591915, -0.7080420872997011]
  - type: unicycle_first_order_0_sphere
    start: [175.6313734822155, 36.388059829390954, 0.887016021969413]
    goal: [105.40955274353881, 206.98994839452826, 1.9560269588019574]
  - type: unicycle_first_order_0_sphere
    start: [12.407680202832145, 138.8005979024297, 2.205332404816396]
    goal: [29.610380591019204, 152.00856663050848, 1.8423024595164428]
  - type: unicycle_first_order_0_sphere
    start: [85.1682355386827, 215.20596767433395, -0.028977959076217807]
    goal: [27.669595961339386, 228.4336104284829, 3.0848145937337685]
  - type: unicycle_first_order_0_sphere
    start: [112.84766977281328, 129.71309152852376, 1.6322236550766531]
    goal: [57.9633206073416, 55.32892798235619, -1.1822074618073999]
  - type: unicycle_first_order_0_sphere
    start: [208.33853031689767, 95.27245145694333, 0.8425684121596233]
    goal: [230.87995158352925, 204.36396886000009, -1.1408723270887626]
  - type: unicycle_first_order_0_sphere
    start: [105.04669194262802, 189.9854832039402, 0.7549970601770677]
    goal: [229.61823172539107, 193.8353954010136, 0.07316774232574375]
  - type: unicycle_first_order_0_sphere
    start: [76.71171852441536, 85.80530498929508, 2.1131153717243656]
    goal: [125.78814660027916, 39.22448597841765, 2.2896015179977987]
  - type: unicycle_first_order_0_sphere
    start: [30.685041906466495, 194.94554526203004, 2.1749140549679735]
    goal: [54.89164404161236, 173.66097512060318, -2.585753410724247]
  - type: unicycle_first_order_0_sphere
    start: [227.55640496712385, 88.83378060100092, -2.038246149815718]
    goal: [38.65000126062224, 226.85848497516952, -0.7475740505206603]
  - type: unicycle_first_order_0_sphere
    start: [204.40921465782822, 104.01521175049399, -0.8810103383150452]
    goal: [40.127160357692865, 83.88261675223788, -0.7583804821612041]
  - type: unicycle_first_order_0_sphere
    start: [170.17115060815297, 45.70859460958487, 0.7220873546415323]
    goal: [159.1814661032943, 174.5242773951298, 0.1731814983173683]
  - type: unicycle_first_order_0_sphere
    start: [79.97338398160096, 53.74878212478944, -1.064143515105747]
    goal: [160.03687769349875, 118.18464929612945, 1.4759799650019598]
  - type: unicycle_first_order_0_sphere
    start: [129.90966161108597, 152.54492496089466, -0.45268275801395585]
    goal: [165.91042744760495, 99.03020906196204, 3.0441207585691243]
  - type: unicycle_first_order_0_sphere
    start: [113.52689629212082, 146.98731399001295, 1.401395948034982]
    goal: [71.79599792871585, 94.01416807928906, 0.11757720866418042]
  - type: unicycle_first_order_0_sphere
    start: [222.2105767064651, 123.63347258146007, -0.2678657569066565]
    goal: [9.534650315223391, 39.42453740916389, -1.017624194830197]
  - type: unicycle_first_order_0_sphere
    start: [202.3237775234365, 11.557186092466477, 2.384774038791268]
    goal: [121.51379630892724, 41.631015084132926, -2.265927586885363]
  - type: unicycle_first_order_0_sphere
    start: [65.91931578759329, 187.54962374735624, -2.819332333942061]
    goal: [117.2610192031582, 148.99871409865295, -1.6580071643877738]
  - type: unicycle_first_order_0_sphere
    start: [12.47993404776982, 51.888455282564735, 0.018724717315796724]
    goal: [85.11664573537331, 162.7134220380432, -1.0994770347201936]
  - type: unicycle_first_order_0_sphere
    start: [222.27117106828297, 214.65089654669225, 2.9138939952482197]
    goal: [167.99431159643493, 107.85119391227234, -0.34954758530930263]
  - type: unicycle_first_order_0_sphere
    start: [164.1939460300956, 116.37685444285809, -2.1351372386408736]
    goal: [223.67175789900497, 57.50557421378837, -1.1211176475331412]
  - type: unicycle_first_order_0_sphere
    start: [170.58970324771704, 51.75684248923528, -3.030816782316426]
    goal: [26.161215992411837, 196.739477205912, -1.4589616517121908]
  - type: unicycle_first_order_0_sphere
    start: [116.26624252465709, 74.99833758173001, -3.0277898649181005]
    goal: [146.30985433432457, 190.37665104540696, 0.8848246224955547]
  - type: unicycle_first_order_0_sphere
    start: [138.65852526500194, 123.67356429553548, 2.4750280240224765]
    goal: [193.96175055394602, 207.5103505841172, -1.0820693415658487]
  - type: unicycle_first_order_0_sphere
    start: [34.09850716847628, 151.69444611065376, 1.344561275456173]
    goal: [99.77750671510697, 16.787939096953036, -1.4905042934330663]
  - type: unicycle_first_order_0_sphere
    start: [93.04620952366112, 184.35670446089304, 2.8371276518241775]
    goal: [50.359741012167234, 129.0594084682985, 0.7125089661802035]
  - type: unicycle_first_order_0_sphere
    start: [200.48832662738496, 232.67243233524644, 1.0200565835880653]
    goal: [160.89140716376312, 33.931520313360274, -2.252198681169448]
  - type: unicycle_first_order_0_sphere
    start: [182.51104953736393, 100.7129229018097, 1.969250628154871]
    goal: [11.408006981376008, 31.428713426417442, -1.1184209727751289]
  - type: unicycle_first_order_0_sphere
    start: [3.8318319444947355, 107.70234132004246, -2.2865092925172554]
    goal: [201.10943664911966, 12.915658880276524, 0.5262693572921968]
  - type: unicycle_first_order_0_sphere
    start: [180.801255993814, 45.31965140256707, 1.263670835587999]
    goal: [178.76624171483286, 192.9472676410501, -0.537299027637125]
  - type: unicycle_first_order_0_sphere
    start: [23.265357669713485, 126.73961446989537, -1.8403597750833776]
    goal: [5.979609446766633, 18.88039896504021, 1.6925467353131651]
  - type: unicycle_first_order_0_sphere
    start: [15.274399427680219, 128.23864213541228, -0.9012416504503773]
    goal: [91.82918851551021, 87.03339716067092, -0.9148618564006625]
  - type: unicycle_first_order_0_sphere
    start: [228.0402874317168, 98.68622209699127, 1.6262700349880896]
    goal: [6.632131148099787, 128.9748903405354, 0.6880586031375486]
  - type: unicycle_first_order_0_sphere
    start: [96.03273795872654, 12.341967701862977, 0.6478713905237656]
    goal: [56.75056702846507, 92.65625735956189, 1.7917529809415704]
  - type: unicycle_first_order_0_sphere
    start: [162.56918690767944, 57.82139344898277, 0.3785208876885533]
    goal: [96.51327301730333, 195.2501246959007, 0.39386399535385674]
  - type: unicycle_first_order_0_sphere
    start: [105.6207526437249, 164.34983674039447, 1.653091693431577]
    goal: [124.13841527384498, 212.6058043004037, 1.7570380793458247]
  - type: unicycle_first_order_0_sphere
    start: [1.989333467267091, 24.00479917889993, 0.5015770304363558]
    goal: [99.14701433688799, 136.96173862972765, 0.49139241107314025]
  - type: unicycle_first_order_0_sphere
    start: [214.8344194925191, 37.27190156643635, -2.8082081561217187]
    goal: [132.2006459053751, 211.97882435185352, -1.591195765703721]
  - type: unicycle_first_order_0_sphere
    start: [139.03939983309428, 201.73295261026485, 3.131998192214837]
    goal: [42.769718923922035, 81.02318672889679, 0.05000823867160564]
  - type: unicycle_first_order_0_sphere
    start: [146.1855468056902, 77.75795835184876, -3.0099687375850026]
    goal: [87.51476343254802, 137.37445045980294, 1.6189341883860893]
  - type: unicycle_first_order_0_sphere
    start: [194.7391141840628, 132.61345073428552, -1.3736744282976305]
    goal: [67.02145422632842, 156.28749750617013, -2.490291537992256]
  - type: unicycle_first_order_0_sphere
    start: [202.74478779858703, 157.99272805976156, 2.4125730650782407]
    goal: [134.11162450375014, 86.24726057390353, -0.7362922398006777]
  - type: unicycle_first_order_0_sphere
    start: [91.43538482837685, 194.96992697931216, 1.056571955084939]
    goal: [152.77921689812584, 68.61231026917686, 2.0344547739709267]
  - type: unicycle_first_order_0_sphere
    start: [67.06280509820006, 5.238046709441902, 1.343832358770717]
    goal: [104.03481520857187, 184.6440225222398, 0.043505719798715425]
  - type: unicycle_first_order_0_sphere
    start: [116.80240934725066, 64.30250655310668, -2.308421795389193]
    goal: [151.78564906829376, 52.83482819834872, 0.6052630972750133]
  - type: unicycle_first_order_0_sphere
    start: [129.43145913812506, 99.85649753710449, -2.7514758557121266]
    goal: [148.35280242934775, 51.9132487131054, -2.355915436309481]
  - type: unicycle_first_order_0_sphere
    start: [113.52950458313167, 134.34765274366688, 0.7242661232436061]
    goal: [154.14260829708346, 215.01801898779914, -2.9342159747414263]
  - type: unicycle_first_order_0_sphere
    start: [37.359729718536954, 1.3450443417989852, 2.5945251026653704]
    goal: [114.57651160754548, 25.22502877817648, 0.8086119921360688]
  - type: unicycle_first_order_0_sphere
    start: [18.664929314131285, 94.44867133196924, -2.8290252720243423]
    goal: [125.52640564781296, 212.62369380938748, 2.6655048630955545]
  - type: unicycle_first_order_0_sphere
    start: [112.95297084349266, 19.81972980518059, -2.28128259728625]
    goal: [218.0095164072323, 76.01624276289094, -0.6927499730428606]
  - type: unicycle_first_order_0_sphere
    start: [164.62868321666102, 37.00086795693477, -2.518090502021793]
    goal: [14.072759810895782, 128.28487569310562, 2.6072000646581026]
  - type: unicycle_first_order_0_sphere
    start: [208.00764368867158, 71.05407057824812, -0.9227812367773431]
    goal: [126.83487257244758, 226.10930185654541, 0.14723525897206446]
  - type: unicycle_first_order_0_sphere
    start: [80.80607863941697, 42.54481050798045, 2.7972159891514004]
    goal: [159.12597887010318, 74.78478281809572, -2.2425965544172]
  - type: unicycle_first_order_0_sphere
    start: [123.14769449378913, 148.55617979543456, 0.04571981914394563]
    goal: [14.905013716267801, 72.25508144579271, 0.6653465873154709]
  - type: unicycle_first_order_0_sphere
    start: [132.82988183748284, 115.04902275419616, -1.216149911651624]
    goal: [92.33512741154841, 177.022004161804, 1.4235768672339928]
  - type: unicycle_first_order_0_sphere
    start: [61.13865447914281, 63.979298113627785, -3.116223313294569]
    goal: [98.02325187360547, 127.00461055374414, -0.9791833025146963]
  - type: unicycle_first_order_0_sphere
    start: [102.5662484873815, 47.98559577899226, 2.280088541809059]
    goal: [182.84560905099354, 79.3896971542085, 0.3594609709887022]
  - type: unicycle_first_order_0_sphere
    start: [54.88139754074233, 87.47413420312077, -2.8881315891181703]
    goal: [215.23830417242894, 188.68661721752125, 0.9494847002213662]
  - type: unicycle_first_order_0_sphere
    start: [148.39898628240311, 54.80719173623756, -0.13379810244368961]
    goal: [183.15356613148722, 20.602183812272358, 2.0384120523427214]
  - type: unicycle_first_order_0_sphere
    start: [137.4886567665362, 137.17452708554362, 2.2300016812047705]
    goal: [26.951075759338462, 172.10359784563693, 3.1063440553735804]
  - type: unicycle_first_order_0_sphere
    start: [141.97269721836068, 211.7020755029441, -1.509230909340987]
    goal: [92.35852861186682, 68.71440521687907, 0.16657908758491846]
  - type: unicycle_first_order_0_sphere
    start: [155.984084350588, 168.89665319520086, 2.5211976088908905]
    goal: [157.03171003073183, 170.40548066371755, 2.3107008282730748]
  - type: unicycle_first_order_0_sphere
    start: [146.19644005877652, 43.76874894976457, 2.529071166403434]
    goal: [208.78881543004172, 65.66091519821728, 0.563114367078362]
  - type: unicycle_first_order_0_sphere
    start: [57.42891817158215, 68.99586039753095, -2.5683308745227884]
    goal: [5.8096782015832344, 73.92106921844368, 0.25110082913078147]
  - type: unicycle_first_order_0_sphere
    start: [95.5374455487543, 111.74190243794625, -0.9934701482072974]
    goal: [162.51891558276853, 152.45385162563437, 0.2318899308208211]
  - type: unicycle_first_order_0_sphere
    start: [17.89259340736583, 13.602702278722731, -2.242981500896289]
    goal: [57.4812690121956, 41.622907221960425, 1.8699839605639506]
  - type: unicycle_first_order_0_sphere
    start: [93.85361181483994, 198.44285250001752, 0.9419185852078069]
    goal: [166.51995557773472, 178.49726498992288, 1.4932887923906888]
  - type: unicycle_first_order_0_sphere
    start: [192.70490680150536, 82.66653099342172, -3.0558760514528376]
    goal: [29.660033423244705, 12.654375881651047, -1.4384977779644998]
  - type: unicycle_first_order_0_sphere
    start: [222.48877036242405, 91.5097196126202, -2.874696633039144]
    goal: [228.97391613252034, 110.32561372799172, 2.8387478929883567]
  - type: unicycle_first_order_0_sphere
    start: [14.786272331689629, 19.574973627371456, 3.1131924422398667]
    goal: [209.90503525511704, 113.7127144445985, -1.0054429120932649]
  - type: unicycle_first_order_0_sphere
    start: [19.864894221574684, 68.28475404049206, -1.405445093947607]
    goal: [224.68872641850558, 33.833568223911215, 2.4236114711259953]
  - type: unicycle_first_order_0_sphere
    start: [101.6482998153298, 28.734654641903514, -1.375407503087424]
    goal: [217.5445614923299, 220.36829360778887, -1.9079783263033927]
  - type: unicycle_first_order_0_sphere
    start: [123.23978526642236, 186.54464880597445, -1.740569891875116]
    goal: [61.146871576383546, 222.29221701560382, 0.8696978275109837]
  - type: unicycle_first_order_0_sphere
    start: [5.246501612726447, 182.3355173827938, 2.8040748767655588]
    goal: [13.346873130126088, 127.50262250735908, 1.312401901755953]
  - type: unicycle_first_order_0_sphere
    start: [55.830997580008045, 93.55462228063267, 1.9946888092681245]
    goal: [97.70852697162012, 109.52108037401882, 2.036993668504042]
  - type: unicycle_first_order_0_sphere
    start: [200.85231607003223, 136.2312322394086, -2.114698436975673]
    goal: [156.07948366218318, 19.39942772010895, -2.415087704342745]
  - type: unicycle_first_order_0_sphere
    start: [62.87815359125927, 110.34112252975602, -3.022853801533004]
    goal: [99.27724438686091, 226.3107752850311, 0.86564624333346]
  - type: unicycle_first_order_0_sphere
    start: [54.6866548993989, 177.35184274374464, 2.2738480634799956]
    goal: [211.17843727281132, 131.0365418712224, -1.0154302557865997]
  - type: unicycle_first_order_0_sphere
    start: [111.00802679910244, 29.94698676560471, -0.1929146908870809]
    goal: [219.18291505498357, 14.526836052156796, -0.09139130201775236]
  - type: unicycle_first_order_0_sphere
    start: [145.82484212382673, 216.15720411641152, -0.437972536615054]
    goal: [159.74166811082193, 48.71321948773382, 0.2645930617674588]
  - type: unicycle_first_order_0_sphere
    start: [53.02856183471042, 127.43380789094, -1.9751549497175513]
    goal: [193.38802811522234, 210.86272643867483, -0.6289024922337538]
  - type: unicycle_first_order_0_sphere
    start: [121.54132703897632, 6.400155048304335, -3.044372404968058]
    goal: [43.35230500690262, 175.10373932388444, -2.615793371837056]
  - type: unicycle_first_order_0_sphere
    start: [202.43128183854793, 41.822235220797, -1.8300775121538797]
    goal: [108.07328650310183, 200.8759437827165, 2.1463517407402577]
  - type: unicycle_first_order_0_sphere
    start: [19.54338970436024, 15.593795679076926, 0.16957722858724944]
    goal: [163.87162963961768, 186.17506497091892, -1.3305766448569438]
  - type: unicycle_first_order_0_sphere
    start: [117.22107892112625, 151.85707878554894, -0.5844383791863903]
    goal: [63.624189704015585, 65.51478341802198, -2.6518327804407784]
  - type: unicycle_first_order_0_sphere
    start: [156.6612345466334, 199.72898462410595, 2.465138507012636]
    goal: [214.65869218635135, 34.74465813088933, -2.292430235852483]
  - type: unicycle_first_order_0_sphere
    start: [225.69440540741536, 162.27001446932093, -1.5110494246432566]
    goal: [29.73842870170359, 71.2274423589209, -0.5105494001682245]
  - type: unicycle_first_order_0_sphere
    start: [226.91450128814557, 191.34360222124326, 1.1908364931342428]
    goal: [214.9490527064863, 116.12372621059711, 2.7192518563968813]
  - type: unicycle_first_order_0_sphere
    start: [102.41116187401933, 129.6218294581266, -1.2418378067441649]
    goal: [216.00929824190848, 217.9080991536545, 1.6119633044415131]
  - type: unicycle_first_order_0_sphere
    start: [212.9106090566991, 137.0825482869031, -1.0934772022524393]
    goal: [67.26668395539863, 171.66786859726716, -0.6303185478450248]
  - type: unicycle_first_order_0_sphere
    start: [133.18790805436328, 21.55453167977196, 2.88297158951527]
    goal: [11.971984311675207, 50.75652184017543, 1.612058838706127]
  - type: unicycle_first_order_0_sphere
    start: [208.8419625623373, 122.8403524421525, -1.2107713228412744]
    goal: [232.31005091001902, 230.8447612352399, 2.639062812256416]
  - type: unicycle_first_order_0_sphere
    start: [5.687875635078583, 24.399359012942803, 0.2124182206553229]
    goal: [52.279553124858595, 136.0839424830539, -2.112864304087601]
  - type: unicycle_first_order_0_sphere
    start: [214.7895057468298, 229.86770005799215, 0.5944749859910092]
    goal: [176.7293019410246, 207.6056470910622, 0.42992351505990367]
  - type: unicycle_first_order_0_sphere
    start: [158.060766597204, 55.48738003400408, -1.965504001554674]
    goal: [36.84995667928291, 229.0455090863321, -0.8854184712992597]
  - type: unicycle_first_order_0_sphere
    start: [63.482811928505704, 164.1864262112686, -0.12132739241778845]
    goal: [132.23869964765555, 45.725830537081144, -0.6155626549333082]
  - type: unicycle_first_order_0_sphere
    start: [29.882262002293288, 27.820968394743094, -2.3784340954327376]
    goal: [18.113956461926982, 48.517434741438315, -2.1632646802442728]
  - type: unicycle_first_order_0_sphere
    start: [3.9048680159206164, 14.278763616433537, -1.5327060990704002]
    goal: [160.06010400347083, 50.65503739698492, -0.4014458185287788]
  - type: unicycle_first_order_0_sphere
    start: [73.39388750008469, 185.74538463525454, -0.3955346141610607]
    goal: [79.72610915384344, 161.99242572981174, -1.5764225390182296]
  - type: unicycle_first_order_0_sphere
    start: [51.98114759101888, 101.09849879221036, -2.661583162520488]
    goal: [210.19959953349124, 129.716905573024, 1.518112912954467]
  - type: unicycle_first_order_0_sphere
    start: [188.83169392141963, 166.34443684134072, -3.0896648635695083]
    goal: [164.63055941212517, 65.88700375091454, -0.7413823905888886]
  - type: unicycle_first_order_0_sphere
    start: [138.8670389729824, 129.57326708918626, -1.519894010830666]
    goal: [55.05907728499633, 169.00827628193477, -1.0607150633510276]
  - type: unicycle_first_order_0_sphere
    start: [23.64206712184183, 45.34791082148964, -0.34195645751133963]
    goal: [94.84702301768023, 186.2325291821869, -2.842533149848612]
  - type: unicycle_first_order_0_sphere
    start: [31.97402389274768, 77.03626417751977, 0.44231697563308625]
    goal: [229.41859873874856, 211.65089147751166, 1.8975303561511998]
  - type: unicycle_first_order_0_sphere
    start: [166.5197277441557, 233.02167643554887, 1.2705389945583025]
    goal: [73.72478501546436, 196.84601355744022, 0.7181750517509697]
  - type: unicycle_first_order_0_sphere
    start: [119.86358682160564, 224.68374732905244, -0.8786161266319295]
    goal: [223.39591210131283, 149.81425132029483, -0.427693567842931]
  - type: unicycle_first_order_0_sphere
    start: [222.8878719232586, 66.46684242951738, -1.796932879532031]
    goal: [157.8506367261069, 193.24429073461278, -2.969974956724708]
  - type: unicycle_first_order_0_sphere
    start: [90.22378854415872, 121.16466369584347, 1.1872512392893801]
    goal: [106.79049990438334, 191.2068848450267, 1.887559948184796]
  - type: unicycle_first_order_0_sphere
    start: [200.93334657567564, 52.59721249080489, -1.7271449875837395]
    goal: [213.74573638780882, 137.71278363515606, -1.1033745418354313]
  - type: unicycle_first_order_0_sphere
    start: [187.2315688512188, 145.78969871032, -3.1185470989600086]
    goal: [111.20824614057021, 90.9293220807151, -3.05029584520152]
  - type: unicycle_first_order_0_sphere
    start: [176.6750394504148, 141.24183953090795, 2.8747252346139103]
    goal: [28.291720482182647, 103.57477161699349, -0.5166847892771846]
  - type: unicycle_first_order_0_sphere
    start: [50.95866700171956, 182.4243148566212, 0.5207957068064486]
    goal: [62.628155464018946, 89.95110764765964, -1.2618369937657423]
  - type: unicycle_first_order_0_sphere
    start: [71.30125587902924, 222.902525678242, 1.37155441067757]
    goal: [75.49062430926327, 63.2489757648165, 2.8382588216084086]
  - type: unicycle_first_order_0_sphere
    start: [219.40417185928294, 114.97601729220504, -1.6292708260015767]
    goal: [185.59480301019647, 190.6461262060519, 1.0346905074420398]
  - type: unicycle_first_order_0_sphere
    start: [179.64775283791107, 109.06937018761367, -2.611969157471877]
    goal: [14.007773578089228, 162.46454181371843, 3.1309338831822]
  - type: unicycle_first_order_0_sphere
    start: [38.33371345021124, 188.87707942799807, 1.0269282166577707]
    goal: [164.6800514238903, 104.11814837629335, -0.34386495288737073]
  - type: unicycle_first_order_0_sphere
    start: [117.09842401838905, 5.242963719854657, -2.541787632473153]
    goal: [81.37970249234131, 100.04338994282512, 1.8265825774155697]
  - type: unicycle_first_order_0_sphere
    start: [173.1588405916422, 44.20701381115107, -2.858954992628021]
    goal: [82.10726201613556, 232.71410476587647, -2.4389019808239794]
  - type: unicycle_first_order_0_sphere
    start: [107.94337317749586, 191.05468976806182, 2.626609023115135]
    goal: [193.43665802839692, 57.17689936198064, -0.04032465648983363]
  - type: unicycle_first_order_0_sphere
    start: [88.60001345239256, 187.18035753664307, 0.8030171353016775]
    goal: [86.78079988968985, 3.950016838646255, 1.8562780591159953]
  - type: unicycle_first_order_0_sphere
    start: [175.39670702331762, 90.33643108975365, -1.663813496395205]
    goal: [4.789811097151528, 86.55476988532965, -3.006091240470585]
  - type: unicycle_first_order_0_sphere
    start: [140.51894574708385, 146.6590055544209, -2.3435332830802844]
    goal: [118.30610556653943, 112.08016460357834, 0.9401400612909523]
  - type: unicycle_first_order_0_sphere
    start: [204.34811407399644, 97.0842764391671, -0.6743732590519809]
    goal: [133.60911957844166, 72.21437015511125, -0.40126432880277285]
  - type: unicycle_first_order_0_sphere
    start: [203.39369839258018, 62.73523473791592, 1.6670017938291393]
    goal: [219.8642008957571, 194.7466429210099, 2.083093090519367]
  - type: unicycle_first_order_0_sphere
    start: [118.35601456369406, 156.8405422302397, 1.7768746891634235]
    goal: [164.26351276818414, 197.38366405111088, -0.350923782346348]
  - type: unicycle_first_order_0_sphere
    start: [223.54327260640545, 74.72755864122492, -1.8463784344783032]
    goal: [141.70515585500502, 81.4725741838934, 2.4879627585063417]
  - type: unicycle_first_order_0_sphere
    start: [144.53556411344846, 26.212226745643513, -1.7655526650104654]
    goal: [43.818780991398214, 109.92619209007492, -1.641173040027382]
  - type: unicycle_first_order_0_sphere
    start: [218.91598661843017, 71.17025824442628, -1.8004334165158098]
    goal: [196.76428499822143, 50.55305005514743, 3.094121251119268]
  - type: unicycle_first_order_0_sphere
    start: [225.5892989250076, 215.92275172960868, 1.479559063652795]
    goal: [220.5426237082817, 146.54906731569432, 2.750233802296873]
  - type: unicycle_first_order_0_sphere
    start: [215.28296028275201, 103.95889300490045, -3.1354787162351383]
    goal: [37.009046603634175, 50.35033362129004, 0.8932111463145942]
  - type: unicycle_first_order_0_sphere
    start: [111.46307192768998, 161.77114010402425, -0.380871306692788]
    goal: [124.15455567009957, 63.73923851752577, -1.1415950980877383]
  - type: unicycle_first_order_0_sphere
    start: [208.71341835258275, 195.8658270045361, -1.7593487388673403]
    goal: [51.53391166627861, 54.15429825538018, -1.6369473729648327]
  - type: unicycle_first_order_0_sphere
    start: [152.08922768726532, 99.19256770215082, 1.778081335759599]
    goal: [98.674622128955, 144.41593167918376, -0.19311996873363535]
  - type: unicycle_first_order_0_sphere
    start: [33.67174549347702, 191.90858753279764, 2.6161884577694208]
    goal: [205.12087594658544, 18.151545632305556, 0.8920504461833456]
  - type: unicycle_first_order_0_sphere
    start: [141.10360180980425, 84.0567054767485, -1.0473403185601606]
    goal: [45.88643376376241, 40.96014921637904, 2.466919537324629]
  - type: unicycle_first_order_0_sphere
    start: [102.69147964732917, 227.60887406546172, 1.6081144038124782]
    goal: [27.155756297034017, 232.6835078725325, -1.9192165946164006]
  - type: unicycle_first_order_0_sphere
    start: [7.216588828481873, 209.7858584917423, 2.058557834778428]
    goal: [145.94998649861208, 185.17837762469614, 0.945237369679802]
  - type: unicycle_first_order_0_sphere
    start: [75.99980266723155, 61.44401541383515, -0.9555519085091357]
    goal: [167.0567601857657, 66.20570928996649, -2.7205013145493098]
  - type: unicycle_first_order_0_sphere
    start: [16.16220944300975, 173.5548844662706, 1.8478008080975572]
    goal: [185.7043658539008, 122.43319715088127, -0.4067007643056626]
  - type: unicycle_first_order_0_sphere
    start: [55.055601379168394, 28.94739490386743, -1.6900340636440079]
    goal: [157.9239324713979, 171.98503168116068, 1.0400732728425757]
  - type: unicycle_first_order_0_sphere
    start: [67.60924783115418, 135.4977311298812, -1.6378376079250403]
    goal: [222.80178904606973, 9.591192755468812, 0.4919207003891968]
  - type: unicycle_first_order_0_sphere
    start: [200.41928748790818, 20.920826355985366, -2.2432449213593566]
    goal: [181.11609545490566, 73.53363077752756, -1.1310699435519789]
  - type: unicycle_first_order_0_sphere
    start: [37.783103391916775, 11.441115461585715, 0.8494950349879056]
    goal: [92.48568197452106, 23.07805918670362, 2.7549889505463003]
  - type: unicycle_first_order_0_sphere
    start: [38.84823500229467, 26.916582999716496, -1.3379805771271058]
    goal: [199.33061764513803, 189.13170164946163, 0.1220557509069824]
  - type: unicycle_first_order_0_sphere
    start: [166.74174161026912, 97.97508855845469, 2.326753793156808]
    goal: [124.03620840202532, 67.77929555645183, -1.325116102602368]
  - type: unicycle_first_order_0_sphere
    start: [21.86762679311496, 203.57103243177062, 2.2955217243569903]
    goal: [54.573059332090615, 182.6283935828067, -0.19876393076333798]
  - type: unicycle_first_order_0_sphere
    start: [125.49150459602764, 217.2242780861118, 2.0694675509742337]
    goal: [188.09274082103317, 148.64883172390083, -0.09995965872453771]
  - type: unicycle_first_order_0_sphere
    start: [195.44928507876543, 100.41203737610091, -1.6615812671129468]
    goal: [128.63024780873772, 12.050192848527477, -2.9993573516095973]
  - type: unicycle_first_order_0_sphere
    start: [224.1794225021577, 76.51696036025808, -1.8067532576539869]
    goal: [199.89157577943604, 207.97671488160276, -2.7290654131979992]
  - type: unicycle_first_order_0_sphere
    start: [190.55181642042615, 66.90638685045681, 0.9036768817127889]
    goal: [38.560325046833256, 98.77336321944897, -2.781968073387928]
  - type: unicycle_first_order_0_sphere
    start: [104.85221768432596, 223.77529540216648, -0.1230198227919792]
    goal: [172.5541589633684, 74.01137423482407, 1.8855970088768936]
  - type: unicycle_first_order_0_sphere
    start: [101.59177387067568, 155.17766432674114, -2.486915243926483]
    goal: [115.17399843450349, 65.55601871674148, -0.273652186833933]
  - type: unicycle_first_order_0_sphere
    start: [181.44014551962178, 69.79557005388776, -1.3998711024310058]
    goal: [190.94268318840108, 163.7493849292361, -2.7486662212373045]
  - type: unicycle_first_order_0_sphere
    start: [219.49833642752387, 179.0624642680759, 2.1345177832520843]
    goal: [182.26016548586864, 195.90542638455665, 1.5467546789121336]
  - type: unicycle_first_order_0_sphere
    start: [86.99827235019853, 168.52616509900395, 0.1570094161758644]
    goal: [113.80408653920479, 22.21282887407515, -1.660044092563791]
  - type: unicycle_first_order_0_sphere
    start: [199.60711126800496, 210.23460662564452, 2.757137001114552]
    goal: [225.57535497120278, 161.1478635639361, -3.0210529145069795]
  - type: unicycle_first_order_0_sphere
    start: [23.219965762533427, 41.01115167138616, 0.7544633556112035]
    goal: [85.7816394014955, 169.86219104772863, 3.0938456985111253]
  - type: unicycle_first_order_0_sphere
    start: [120.11155267616819, 203.94843818295172, -2.5262442054399097]
    goal: [95.84763051079773, 143.21067238150772, 0.3753467319650672]
  - type: unicycle_first_order_0_sphere
    start: [25.911819994317735, 22.960103158663404, 0.7562459001922175]
    goal: [179.0594816803346, 113.95613680999848, 1.8149532626382614]
  - type: unicycle_first_order_0_sphere
    start: [119.37256445820053, 232.87957397147807, 0.15028606095081143]
    goal: [25.55505161973553, 208.3225481559449, 2.1738297510908904]
  - type: unicycle_first_order_0_sphere
    start: [86.35625310015304, 78.00243060025137, -0.012906940520144516]
    goal: [13.762919301914145, 71.07210632068379, -0.46141321687544945]
  - type: unicycle_first_order_0_sphere
    start: [114.52342778365578, 110.89576991923488, -2.5911664804840737]
    goal: [210.64453332380276, 11.037617420624954, -0.604141584830475]
  - type: unicycle_first_order_0_sphere
    start: [85.84425070610875, 109.08130426468212, -1.2056594133089118]
    goal: [24.200689524671244, 203.70771099279978, 0.6691916411343763]
  - type: unicycle_first_order_0_sphere
    start: [220.14517048867083, 104.62001620342083, -2.328699329022906]
    goal: [56.361735407485035, 43.13753999285032, 1.3593503029985445]
  - type: unicycle_first_order_0_sphere
    start: [218.85403689167808, 94.92967407919832, -0.19069943465013095]
    goal: [64.96763814084743, 129.7679861478182, 1.754507977333784]
  - type: unicycle_first_order_0_sphere
    start: [151.15331295763826, 217.39173028557948, -1.4007240274246002]
    goal: [23.804571957758903, 13.75795672781518, -3.091398333264422]
  - type: unicycle_first_order_0_sphere
    start: [167.24139941737062, 41.51825729624706, -0.4000750131712465]
    goal: [191.24993367834625, 60.847235569031284, 3.0965937735623577]
  - type: unicycle_first_order_0_sphere
    start: [31.467575301716707, 218.98767116393327, -2.358326201217668]
    goal: [4.843383913239984, 108.32293642852693, 0.6430391382601273]
  - type: unicycle_first_order_0_sphere
    start: [15.828401542661712, 91.59625159927648, 1.911988046333649]
    goal: [90.1256734009549, 144.1699883613615, 1.3491606662542948]
  - type: unicycle_first_order_0_sphere
    start: [22.019012065634328, 60.99304466328007, 1.2782816806350148]
    goal: [17.503984288297673, 182.97039890215981, -2.083482495294648]
  - type: unicycle_first_order_0_sphere
    start: [63.44957296251674, 141.26987603908069, -0.37497471262625837]
    goal: [173.81701265255322, 121.10120501809216, 0.1939446137714631]
  - type: unicycle_first_order_0_sphere
    start: [197.54838972159848, 88.53012276213525, 0.6759475118337122]
    goal: [7.822687696838836, 127.86192204135203, -3.092457963337078]
  - type: unicycle_first_order_0_sphere
    start: [194.20335784843874, 164.27476714164382, -2.774926366359403]
    goal: [153.63521680975506, 91.80086342516452, -1.0699203156594908]
  - type: unicycle_first_order_0_sphere
    start: [41.75793998327237, 199.89745714420405, 0.606652782321996]
    goal: [80.99547275698677, 7.877307903871099, -0.8064529727491077]
  - type: unicycle_first_order_0_sphere
    start: [167.14426169951935, 24.642331999076248, 2.102671562229519]
    goal: [57.514427898636605, 48.91837961062896, -1.0242158241387824]
  - type: unicycle_first_order_0_sphere
    start: [119.84574029013078, 85.36255978144943, -1.1158560828346844]
    goal: [155.0129584729066, 82.12211956252287, -2.6134220316928083]
  - type: unicycle_first_order_0_sphere
    start: [180.11556393047144, 124.53585065009888, 0.5425653059795907]
    goal: [132.28306685236905, 139.14511756483338, -1.564629181750657]
  - type: unicycle_first_order_0_sphere
    start: [51.09118178114403, 190.88437123982106, -0.49701044918578585]
    goal: [65.30321090450201, 100.73208814206056, -2.365363834083008]
  - type: unicycle_first_order_0_sphere
    start: [197.31048392551946, 225.5624194769107, -2.488970905895502]
    goal: [1.853007017274461, 85.8412478113988, 0.5853404894577849]
  - type: unicycle_first_order_0_sphere
    start: [73.61962262036913, 55.05189857684552, -0.047357974834183025]
    goal: [82.08093511274687, 170.30353110871908, -2.5173601239998664]
  - type: unicycle_first_order_0_sphere
    start: [45.42330102173504, 231.0383166860615, 2.253998170784385]
    goal: [75.00663139282702, 205.0582142445144, 1.2631580768943467]
  - type: unicycle_first_order_0_sphere
    start: [114.12617559458029, 78.00463487629655, -2.0605527807560846]
    goal: [64.02406782628832, 227.3747996768557, -1.8223562639198703]
  - type: unicycle_first_order_0_sphere
    start: [42.38865660061762, 3.8621103976268727, -2.6767007292949905]
    goal: [104.86378440866346, 224.29331413720476, 0.7380842705725379]
  - type: unicycle_first_order_0_sphere
    start: [194.94330237093064, 117.3594847719871, 1.2270262416967164]
    goal: [143.2766129367182, 91.8642308831039, 1.9206025741739072]
  - type: unicycle_first_order_0_sphere
    start: [149.10445842155698, 94.62194438011392, 2.7178667515039976]
    goal: [191.20460472158868, 143.42950061731003, 0.0654299922868935]
  - type: unicycle_first_order_0_sphere
    start: [115.2969209264862, 56.51451086953519, 2.2536809110280425]
    goal: [115.08301720667221, 180.81207239898868, -3.1194053054503197]
  - type: unicycle_first_order_0_sphere
    start: [190.17834988166697, 171.11222043516818, -2.232983736932116]
    goal: [25.25758888360596, 218.7866464113848, -2.2193359688185903]
  - type: unicycle_first_order_0_sphere
    start: [68.83280355125619, 73.07897997952952, -1.129513591169927]
    goal: [137.37234928433043, 2.1335830328741276, -2.4966805335529747]
  - type: unicycle_first_order_0_sphere
    start: [28.478473401281786, 164.3602245640585, 0.5853736193032355]
    goal: [54.939419930938946, 28.289027517327316, -1.6513088916199579]
  - type: unicycle_first_order_0_sphere
    start: [79.79132787194634, 192.14285609817412, -0.6805508619265828]
    goal: [152.29525465074664, 3.076426305461627, 1.8897146480606768]
  - type: unicycle_first_order_0_sphere
    start: [143.71736246733616, 174.39866638891513, 0.16381724114765506]
    goal: [36.00566043852067, 118.20794850646806, -2.0452770157343236]
  - type: unicycle_first_order_0_sphere
    start: [23.259325107209186, 215.5648812778399, 3.042197784538156]
    goal: [173.87757832666276, 17.16116600159804, 1.5229039227840593]
  - type: unicycle_first_order_0_sphere
    start: [1.8879826559665207, 175.29110391803277, -2.3115503270412523]
    goal: [96.45576516699964, 16.285868861098642, -2.964082988812716]
  - type: unicycle_first_order_0_sphere
    start: [89.25904768714882, 205.2957752140493, -2.4563518496949954]
    goal: [212.7500299882239, 127.96165018598427, 0.7012531629051115]
  - type: unicycle_first_order_0_sphere
    start: [34.44301333881726, 83.8157382383468, 2.0182707897677155]
    goal: [1.525422101986592, 52.96028677365808, -2.0990487597050587]
  - type: unicycle_first_order_0_sphere
    start: [121.19025952202657, 132.42579769584054, 2.72750735690318]
    goal: [215.10941807189963, 23.502772965658995, 2.061589029733172]
  - type: unicycle_first_order_0_sphere
    start: [94.41848457719634, 51.332581608280215, -0.11618059142634918]
    goal: [49.25253273414167, 47.47768984903709, 2.834451033932317]
  - type: unicycle_first_order_0_sphere
    start: [60.28759157863231, 69.30796578996855, -2.9501548758189453]
    goal: [78.7143783948378, 127.81321321027275, -0.06496572935772038]
  - type: unicycle_first_order_0_sphere
    start: [113.58058304278823, 216.69677186057737, 0.5300491768633675]
    goal: [201.26595849758115, 186.11815566567861, -0.6882122488350593]
  - type: unicycle_first_order_0_sphere
    start: [75.04116699457681, 154.64022821742293, 1.4489183405505175]
    goal: [222.5607052469739, 157.4091130846728, 2.9387713150315937]
  - type: unicycle_first_order_0_sphere
    start: [131.12308187021833, 176.92482513491683, -2.602307258460899]
    goal: [145.92202343779707, 43.2990941920548, 2.5364178769487635]
  - type: unicycle_first_order_0_sphere
    start: [133.73035766090194, 126.49585082330898, -0.8970336105407428]
    goal: [107.65895730875819, 153.56369485800397, -1.7910346090282634]
  - type: unicycle_first_order_0_sphere
    start: [49.32393726846833, 163.01244269082397, -0.5472899345759101]
    goal: [19.662346537640218, 52.949175738052354, -1.0990142841810715]
  - type: unicycle_first_order_0_sphere
    start: [10.933450881789666, 36.353948237077695, 2.1255958377668405]
    goal: [151.47236861221813, 16.699117843959026, 0.5641764195248271]
  - type: unicycle_first_order_0_sphere
    start: [144.80958076914524, 66.49076946541896, 1.058473531949634]
    goal: [91.39984022697091, 138.79110530863633, -2.555391889713494]
  - type: unicycle_first_order_0_sphere
    start: [68.13003904177279, 67.09216830568701, 2.7683648831267407]
    goal: [150.9010688786225, 208.90014293044595, -0.04263269307719231]
  - type: unicycle_first_order_0_sphere
    start: [182.04405834643066, 82.40953925645977, 1.1622668370942542]
    goal: [63.370848392466385, 179.7038900401303, -1.3550713703030342]
  - type: unicycle_first_order_0_sphere
    start: [153.63844276333134, 151.35165406124798, 1.2556768758605088]
    goal: [93.60884375108769, 45.381193704438246, 2.5081823224070314]
  - type: unicycle_first_order_0_sphere
    start: [60.50585397909769, 5.52761317661784, 2.6216108077388167]
    goal: [3.9648581739104225, 228.65678458992295, -1.876363878889543]
  - type: unicycle_first_order_0_sphere
    start: [149.57668517091878, 100.07023938251118, 1.3865035332475752]
    goal: [102.3474575471481, 163.89150230776463, -0.46123287823861947]
  - type: unicycle_first_order_0_sphere
    start: [213.43710807578336, 47.10138096632322, 2.843452788499147]
    goal: [39.68643634212662, 117.26656656191344, 2.979530498705076]
  - type: unicycle_first_order_0_sphere
    start: [91.00899015313105, 189.16637413411038, 3.0398768405084606]
    goal: [16.210733690192296, 26.732685626144637, 0.9602284728140944]
  - type: unicycle_first_order_0_sphere
    start: [15.71970720969767, 67.19636283862076, 1.9078046560817405]
    goal: [177.31133726726873, 56.47482693851611, 0.4778230196763449]
  - type: unicycle_first_order_0_sphere
    start: [203.0050729910709, 113.19529914401599, 1.652533768930688]
    goal: [126.5856252539242, 36.122658588330275, 2.0006123190886296]
  - type: unicycle_first_order_0_sphere
    start: [98.8763051622953, 33.478891777644726, 2.951143587819476]
    goal: [44.08275863952916, 85.01008894425092, 2.011981322086127]
  - type: unicycle_first_order_0_sphere
    start: [169.1250600456075, 166.0967705904313, 2.347347313636548]
    goal: [174.1850602605146, 15.448361678961556, 1.8409167050058732]
  - type: unicycle_first_order_0_sphere
    start: [160.35171637412768, 141.7874763909017, 0.15887812437222504]
    goal: [54.915524905797156, 231.33570158204714, 0.36875492557872613]
  - type: unicycle_first_order_0_sphere
    start: [116.7550617906105, 44.43915268369341, 0.7925464588648228]
    goal: [137.94077786830812, 116.66646510026533, -2.8157592024290343]
  - type: unicycle_first_order_0_sphere
    start: [117.88283565409185, 135.43028983222237, 1.6690434158800223]
    goal: [140.9140888025352, 167.08914216876747, 0.7895028320636674]
  - type: unicycle_first_order_0_sphere
    start: [13.037669648666261, 69.012309683133, 0.76433653666037]
    goal: [165.11081166559575, 56.06430814210872, 1.399911851655891]
  - type: unicycle_first_order_0_sphere
    start: [64.48370841816785, 145.15210049516332, -1.0931693062882446]
    goal: [191.1429241560629, 224.49049806097398, 0.025875010356385175]
  - type: unicycle_first_order_0_sphere
    start: [1.3634881167006108, 166.2669571829647, -1.7037154879490415]
    goal: [130.17067501768335, 169.48226210143693, 1.661880974024113]
  - type: unicycle_first_order_0_sphere
    start: [210.99666798205993, 151.19014218405343, -2.718929297092569]
    goal: [65.3702891396749, 89.43063153918847, 0.2913307860206866]
  - type: unicycle_first_order_0_sphere
    start: [73.40907091157072, 52.105837304322705, 1.860121427692886]
    goal: [220.07673225228584, 133.27719503855118, -2.0183868302522225]
  - type: unicycle_first_order_0_sphere
    start: [126.13453445336005, 187.1774872450635, 0.4718554269754045]
    goal: [76.53374981119242, 44.91509422103278, 2.160845844848348]
  - type: unicycle_first_order_0_sphere
    start: [145.3017181855454, 64.20916746772662, 2.2869265523959497]
    goal: [42.252397015842064, 58.38319143875556, -0.5797447330333112]
  - type: unicycle_first_order_0_sphere
    start: [25.75243670098395, 196.2676081751199, 1.0542322519188456]
    goal: [192.00102797520887, 230.55593126955324, 0.914814899894905]
  - type: unicycle_first_order_0_sphere
    start: [95.48032667116824, 159.22945176012846, -0.03200007670200389]
    goal: [110.69614459034472, 168.389696116085, -1.7691196346584794]
  - type: unicycle_first_order_0_sphere
    start: [153.4254414703141, 43.51086164923762, -2.1577209484751254]
    goal: [26.11013950734522, 10.890033888988434, 0.0634703580404472]
  - type: unicycle_first_order_0_sphere
    start: [144.07950924345738, 143.72784233777722, 1.4644236125965637]
    goal: [163.75147387036287, 61.14836855547013, 0.5636949645698759]
  - type: unicycle_first_order_0_sphere
    start: [77.22088388532026, 99.34966996939093, 0.8859979726353062]
    goal: [225.67601393412897, 30.82602806108688, 1.426631450472125]
  - type: unicycle_first_order_0_sphere
    start: [123.9748424932205, 125.90717256437303, -0.7117114861922484]
    goal: [67.17962492641475, 44.87103806613544, -0.02606819603642041]
  - type: unicycle_first_order_0_sphere
    start: [170.87134206286976, 65.30263456021842, -1.6703397463733416]
    goal: [138.4470518546214, 25.632256627320945, -3.1130897371771007]
  - type: unicycle_first_order_0_sphere
    start: [114.52057688947319, 100.4932907370735, -3.016122102567856]
    goal: [125.81984061991787, 6.179881726749745, -1.1803116853988753]
  - type: unicycle_first_order_0_sphere
    start: [70.76992450229275, 217.08645083437676, 1.6293349546238423]
    goal: [11.98279696564437, 211.84105985816376, 2.5188280269470535]
  - type: unicycle_first_order_0_sphere
    start: [29.43631441521957, 53.90683382578039, -2.4986974247425193]
    goal: [114.47561601463866, 8.096682816161316, 0.621703702832149]
  - type: unicycle_first_order_0_sphere
    start: [125.67797787901732, 125.25955409126624, 0.3660848025233703]
    goal: [228.7442479823995, 177.00549899938355, -2.038092074291992]
  - type: unicycle_first_order_0_sphere
    start: [13.224138542671877, 224.2951648589927, 1.9724724550631185]
    goal: [48.20625184505841, 157.9709135887308, 2.1792041141695595]
  - type: unicycle_first_order_0_sphere
    start: [117.3371274291647, 41.60197139651937, 0.9662031187346809]
    goal: [39.953527795709114, 32.2036185632329, 0.1847309305245517]
  - type: unicycle_first_order_0_sphere
    start: [44.079098402192585, 109.77098444071405, -2.6826821110859593]
    goal: [77.34560730345322, 75.53524830893342, 1.5162660742957268]
  - type: unicycle_first_order_0_sphere
    start: [168.60254720629703, 163.46747843031838, -1.126965648627836]
    goal: [86.2359804433942, 76.50543073496085, 0.40079296893987326]
  - type: unicycle_first_order_0_sphere
    start: [225.3205716885704, 2.2498820325721742, -2.540587121204716]
    goal: [226.32916628949616, 37.88786029638054, 0.3015858101013351]
  - type: unicycle_first_order_0_sphere
    start: [223.36413496622637, 87.36467476351801, 1.019897984479809]
    goal: [117.15163034784509, 9.505268122006287, 1.2503125462200924]
  - type: unicycle_first_order_0_sphere
    start: [70.5029852264687, 180.7908146324384, -0.546932163937004]
    goal: [3.1589399984539455, 206.92205422912528, 2.8637053227283378]
  - type: unicycle_first_order_0_sphere
    start: [138.94901133422212, 192.95266207037577, 1.6491956744094969]
    goal: [3.3445730722798666, 61.72031583688565, 2.0307516659279683]
  - type: unicycle_first_order_0_sphere
    start: [144.8412656432499, 190.8222897701615, 1.3323337184442785]
    goal: [105.27851911280668, 212.26451962703496, 1.3672595032686834]
  - type: unicycle_first_order_0_sphere
    start: [12.758937762690072, 128.160948074575, 0.8623945583422339]
    goal: [176.81154012457148, 9.905444170309941, 2.236326909314317]
  - type: unicycle_first_order_0_sphere
    start: [165.72764032615345, 5.355906064797484, 1.0031434101295247]
    goal: [32.664158916329846, 215.6328684811491, -0.5752340720069742]
  - type: unicycle_first_order_0_sphere
    start: [161.4151605607925, 54.138316878549084, -2.8131825991398096]
    goal: [59.333112017070746, 212.19193158244943, 1.355684655735124]
  - type: unicycle_first_order_0_sphere
    start: [191.21752994968026, 193.5621570118034, 0.901321667800123]
    goal: [50.35480426462322, 74.2104084742964, -1.4996509875514696]
  - type: unicycle_first_order_0_sphere
    start: [175.1647335980141, 222.3528297744726, -0.1645379695464042]
    goal: [85.3318450208481, 223.65068087825912, 1.4427523383262226]
  - type: unicycle_first_order_0_sphere
    start: [8.826816803846658, 7.064998398065757, 2.0390271749005704]
    goal: [183.27502999920497, 220.83555437098448, 3.1368310230965406]
  - type: unicycle_first_order_0_sphere
    start: [185.0483989766204, 66.60906955652253, 1.397722861090215]
    goal: [108.10544507138387, 199.50788299618011, 1.0299434085598014]
  - type: unicycle_first_order_0_sphere
    start: [146.7296252610515, 138.60406737849598, 1.7440750730945238]
    goal: [124.87343455373464, 156.20740891722116, -3.0866282763854644]
  - type: unicycle_first_order_0_sphere
    start: [188.330954096474, 113.10710460346812, -1.9918623736487775]
    goal: [99.00761499924766, 37.91447907012946, 0.03982693034145157]
  - type: unicycle_first_order_0_sphere
    start: [132.31184844945153, 4.2677257876152055, 2.0043089988251452]
    goal: [24.118524185184512, 111.9132784289245, -1.1802714854946559]
  - type: unicycle_first_order_0_sphere
    start: [198.49234526567696, 24.666422271415822, -1.5167012835312252]
    goal: [142.54971987716732, 52.19701620750144, 2.9705901492070534]
  - type: unicycle_first_order_0_sphere
    start: [43.78678844005926, 120.88891131804071, -2.226711787679645]
    goal: [202.8114111834333, 27.263404924084536, 0.39654643745524165]
  - type: unicycle_first_order_0_sphere
    start: [32.979693638963816, 218.5892066007562, 0.5764009122656244]
    goal: [134.63192684876373, 107.45482966405835, -1.019975686196756]
  - type: unicycle_first_order_0_sphere
    start: [180.0280348461474, 81.32570633776076, 1.0398259314822615]
    goal: [143.2768084482715, 187.73892553617586, 0.793183946929719]
  - type: unicycle_first_order_0_sphere
    start: [91.78609010296961, 59.10024632814435, -0.0525506386313479]
    goal: [220.28423837176726, 99.93595146266229, 2.0600357272517718]
  - type: unicycle_first_order_0_sphere
    start: [206.61703808268945, 92.34998099121498, 2.799864101780405]
    goal: [57.06742953225376, 67.01169025051946, -1.4873577257255475]
  - type: unicycle_first_order_0_sphere
    start: [157.20207580466942, 196.75186221802798, -1.9956379864796405]
    goal: [69.14512029896093, 9.961829994875933, -2.0908985203274026]
  - type: unicycle_first_order_0_sphere
    start: [51.62881550608861, 66.23776765801858, -0.5793782087820598]
    goal: [144.41923953736483, 71.29359616393852, -2.8707314804806794]
  - type: unicycle_first_order_0_sphere
    start: [25.12591029811784, 60.17542070578902, -2.6034465132724747]
    goal: [128.5692852385204, 176.87004759973442, -0.2251288438071235]
  - type: unicycle_first_order_0_sphere
    start: [199.6415889918984, 80.49403666133287, 1.1709131147533958]
    goal: [17.483725246241153, 38.13517493472338, -0.5661802296349152]
  - type: unicycle_first_order_0_sphere
    start: [62.428631678363374, 17.913389706319215, -0.1379641063177548]
    goal: [146.25183956499131, 198.25013381197184, 0.25400309137371435]
  - type: unicycle_first_order_0_sphere
    start: [104.27042551665963, 178.71951278577788, 1.2674019242202696]
    goal: [76.26601224609476, 90.42408465916341, -0.8047028429400722]
  - type: unicycle_first_order_0_sphere
    start: [230.66290952789237, 144.97346889982657, 1.6470084432382786]
    goal: [155.20632356642713, 207.58841049484212, 0.9262198376700894]
  - type: unicycle_first_order_0_sphere
    start: [198.57793350431052, 30.959800037577285, 2.4641681573438907]
    goal: [66.75684380954793, 16.37342230895831, -1.766258721617476]
  - type: unicycle_first_order_0_sphere
    start: [33.813672847547636, 11.382850770332917, 2.1755674180009033]
    goal: [117.3839042518301, 134.12637996800422, 2.7566009536333063]
  - type: unicycle_first_order_0_sphere
    start: [128.11095922578505, 145.5567686799395, 0.5231982440607128]
    goal: [117.03845214760709, 112.81368718451212, -0.8638993408531754]
  - type: unicycle_first_order_0_sphere
    start: [191.7853170740925, 138.75835726515862, -0.14923951621490694]
    goal: [227.83214544686763, 174.8371608231103, 0.3953459282883842]
  - type: unicycle_first_order_0_sphere
    start: [134.66932210862936, 212.63773737064344, -0.8166253351791073]
    goal: [166.0983545788836, 226.19587526884345, 1.7701307622578586]
  - type: unicycle_first_order_0_sphere
    start: [14.46798127071822, 138.28872204348946, -0.14164883251524474]
    goal: [198.61758064296956, 28.391760507205596, -0.8976142598835444]
  - type: unicycle_first_order_0_sphere
    start: [51.178815777469296, 180.78790106134798, -1.4040902737409295]
    goal: [179.66630492295513, 159.1703219923101, 0.7219090136592112]
  - type: unicycle_first_order_0_sphere
    start: [9.428621358146307, 112.27121155020363, 0.5598903438754554]
    goal: [203.63673351343522, 43.946557230710674, -1.6557083172989726]
  - type: unicycle_first_order_0_sphere
    start: [217.33291425841787, 51.1861957344314, 0.8419101166716754]
    goal: [15.364034634597378, 156.28787737468787, 0.9482628347766386]
  - type: unicycle_first_order_0_sphere
    start: [88.0845495467684, 185.23546079301508, -0.7064353778767516]
    goal: [114.43806399269066, 13.300281230452407, -1.8257185828107814]
  - type: unicycle_first_order_0_sphere
    start: [7.86297338387814, 116.5506425367154, 1.0025989007153635]
    goal: [78.69064594047191, 108.28894732933678, -1.7823947521441046]
  - type: unicycle_first_order_0_sphere
    start: [75.44847854045007, 111.26451157480119, -1.1816322995614015]
    goal: [192.72121688549703, 160.720383778165, 1.9718799523417179]
  - type: unicycle_first_order_0_sphere
    start: [89.19277571983197, 8.115059336928875, -3.139202781635356]
    goal: [45.6464456376911, 218.87497240937753, 2.04942816880249]
  - type: unicycle_first_order_0_sphere
    start: [11.018358979040592, 58.640893953957686, 0.21582287163492708]
    goal: [87.20747863859481, 46.30600319748692, 0.10183503272904071]
  - type: unicycle_first_order_0_sphere
    start: [138.9211773935409, 91.59855957608946, 2.508313472945498]
    goal: [14.930885516909848, 28.091311361413393, -2.1907097731176326]
  - type: unicycle_first_order_0_sphere
    start: [89.25616715251671, 146.07631287467584, -0.5588047210725051]
    goal: [65.21343368813213, 40.31685524071747, -1.0920686138075166]
  - type: unicycle_first_order_0_sphere
    start: [167.35698641852147, 181.51836347244537, 1.9930589298553825]
    goal: [124.12825177393813, 221.1714398906952, -2.1408037945862524]
  - type: unicycle_first_order_0_sphere
    start: [207.27728879050196, 57.37993375495848, -0.5390846612078706]
    goal: [178.62216572169277, 72.52395321925772, -3.0221913654766683]
  - type: unicycle_first_order_0_sphere
    start: [109.35894175521948, 215.54438081050108, -0.9965592956728173]
    goal: [194.18358325472616, 144.56635771364748, -0.2640610678743851]
  - type: unicycle_first_order_0_sphere
    start: [202.4057739342168, 220.69432342403076, 3.1033504362058784]
    goal: [170.3901454104711, 197.12142119750345, 0.025694303302690624]
  - type: unicycle_first_order_0_sphere
    start: [171.17242319687128, 55.94275658365635, 1.4855736117304215]
    goal: [10.998809089443645, 69.94698364539232, -0.8069011010650371]
  - type: unicycle_first_order_0_sphere
    start: [9.177917396727489, 110.45492501468566, -0.37966798710082017]
    goal: [74.88036603976431, 191.44231509185704, 3.066420718041054]
  - type: unicycle_first_order_0_sphere
    start: [189.33660577150127, 43.33476989542885, 1.6245568710425653]
    goal: [21.48012832115836, 40.550239170430324, -0.5122427806282603]
  - type: unicycle_first_order_0_sphere
    start: [82.88363678987162, 86.51850648920582, -0.08787382305807823]
    goal: [33.83748292282835, 64.50561367882534, -1.1122849166366136]
  - type: unicycle_first_order_0_sphere
    start: [29.168346283193184, 128.9815848437559, 0.09745896683519639]
    goal: [25.010455466686476, 211.1505778941009, -2.8595834021755993]
  - type: unicycle_first_order_0_sphere
    start: [149.5860431480022, 68.96397827500135, 1.2090001510411685]
    goal: [125.23352619844574, 31.458781580661075, -0.594468329697837]
  - type: unicycle_first_order_0_sphere
    start: [65.30144833149927, 44.87746575030628, 1.429245604155141]
    goal: [189.17433400551099, 145.1575612010542, 0.9096022404208588]
  - type: unicycle_first_order_0_sphere
    start: [34.663660369367115, 127.38605081926427, -1.2009345003164247]
    goal: [129.24215649741544, 160.96561329417807, -0.012636900334191736]
  - type: unicycle_first_order_0_sphere
    start: [176.8787962029883, 148.41636597330205, -1.5723903652002413]
    goal: [64.95790713315887, 84.1837099247797, 2.1168262205826167]
  - type: unicycle_first_order_0_sphere
    start: [1.144202599653053, 84.9071530806423, 3.0568010188780734]
    goal: [64.21312081223638, 193.69050913114754, 0.9941903980616162]
  - type: unicycle_first_order_0_sphere
    start: [127.59217921322383, 159.7561659030192, 1.8461988496103565]
    goal: [148.63353474962008, 147.88309963533874, -0.9563547407877704]
  - type: unicycle_first_order_0_sphere
    start: [154.14889507422043, 65.5495985199304, 0.4555726690305697]
    goal: [109.60134688933286, 147.72294915006677, -0.6689120900311445]
  - type: unicycle_first_order_0_sphere
    start: [72.8663756785128, 79.48154588540554, -0.6344526219851176]
    goal: [181.3637711945643, 42.70890800518337, -2.900940397277755]
  - type: unicycle_first_order_0_sphere
    start: [27.558139123426297, 35.15639286781941, -1.4104880114125007]
    goal: [88.02914147459427, 64.5903929927548, -1.2570665065043864]
  - type: unicycle_first_order_0_sphere
    start: [42.85022058759797, 95.2472342074246, 2.5045076688007075]
    goal: [66.19324342508644, 72.00899499935835, -0.31956954817728045]
  - type: unicycle_first_order_0_sphere
    start: [12.234272019854012, 164.12424591029284, 2.711680250573253]
    goal: [153.9711391341266, 195.32954333893255, -1.6911208394999793]
  - type: unicycle_first_order_0_sphere
    start: [194.15892170149507, 136.9540748807948, 1.1677101095570608]
    goal: [152.78843567354224, 215.8446621397155, 2.3871910359309867]
  - type: unicycle_first_order_0_sphere
    start: [55.54168849951603, 137.38121931153412, -2.973347909482235]
    goal: [39.93116127358957, 177.83208371007103, 1.6025140950096937]
  - type: unicycle_first_order_0_sphere
    start: [197.48240845801985, 216.56903105570052, 3.1060103408135546]
    goal: [100.004641078676, 144.81543396310568, 0.19065150523086594]
  - type: unicycle_first_order_0_sphere
    start: [211.79065241964653, 184.90412727950792, -3.019351608833876]
    goal: [19.44752443378115, 70.02499923873378, 0.21602987990540656]
  - type: unicycle_first_order_0_sphere
    start: [212.10249993484666, 152.42921004276153, -0.8308893994824031]
    goal: [39.17124960506999, 24.99031934445753, -2.8192618188248297]
  - type: unicycle_first_order_0_sphere
    start: [165.09076352210263, 134.3477077966201, 1.4218383867215323]
    goal: [73.29170237799173, 152.17576707855068, -2.394467796164473]
  - type: unicycle_first_order_0_sphere
    start: [87.71043577615052, 110.84141920146793, -0.2309909136984971]
    goal: [195.06831635825796, 51.665077842822974, -0.017789206931528856]
  - type: unicycle_first_order_0_sphere
    start: [56.86638167961161, 66.28946672950359, -0.7992418529650234]
    goal: [224.2007034294223, 136.4716984558895, -1.5800829360773114]
  - type: unicycle_first_order_0_sphere
    start: [213.49603609515924, 105.29615126401075, 0.35889142697037224]
    goal: [107.53720807454013, 47.84133790411373, 2.07192092835343]
  - type: unicycle_first_order_0_sphere
    start: [219.63037210895217, 142.65169905255811, 1.1172138728428047]
    goal: [149.82537980124278, 123.22462378363313, -2.8178720110323408]
  - type: unicycle_first_order_0_sphere
    start: [173.56189590027464, 102.37067014949096, 0.7791205975695092]
    goal: [180.85814225536615, 119.72148962877732, -0.39184581779742267]
  - type: unicycle_first_order_0_sphere
    start: [32.59846631614211, 206.43226381244213, -0.8424841363068287]
    goal: [206.84304208168948, 153.94836748858657, 2.1542555407472754]
  - type: unicycle_first_order_0_sphere
    start: [133.49306495215149, 148.77527769718847, 2.8772357238719604]
    goal: [204.0928981638879, 5.182648074326209, 0.7130888135858857]
  - type: unicycle_first_order_0_sphere
    start: [230.25260935825978, 71.72769141127428, 2.389855356266046]
    goal: [223.6249965759572, 27.86816827405763, 0.8708484547690798]
  - type: unicycle_first_order_0_sphere
    start: [8.93332642498569, 177.98398661357172, -1.9867839386713455]
    goal: [149.33536368570526, 14.09040398604507, 1.4793370653877407]
  - type: unicycle_first_order_0_sphere
    start: [89.92949966095077, 144.03974507194033, -1.5796325284792945]
    goal: [12.858603992538828, 162.6328322014708, -2.2951193606637803]
  - type: unicycle_first_order_0_sphere
    start: [167.90884412460483, 82.11676917146028, 0.7201699276954265]
    goal: [86.13722621787461, 186.26931664367015, 0.9910784098950867]
  - type: unicycle_first_order_0_sphere
    start: [55.60493615063737, 19.238436287251556, 2.6443026510338594]
    goal: [87.06156039776539, 134.8007210948054, 1.4084319241981076]
  - type: unicycle_first_order_0_sphere
    start: [150.72093549370788, 67.75274139319292, 1.7873126596461937]
    goal: [112.89329822687705, 162.36298150707788, 3.1293946147025755]
  - type: unicycle_first_order_0_sphere
    start: [63.73296658971033, 229.3446182140807, 1.1752983260571872]
    goal: [214.5467082385202, 224.64698754859202, -0.4219742765935961]
  - type: unicycle_first_order_0_sphere
    start: [49.68044821611896, 106.64433749055178, -1.5413135022286895]
    goal: [172.06339132368592, 30.62367836336518, 0.8989492248793205]
  - type: unicycle_first_order_0_sphere
    start: [79.78170151695748, 26.499364967682137, 2.5946337173077403]
    goal: [129.5705252765509, 123.58502024701345, 2.7696399527135176]
  - type: unicycle_first_order_0_sphere
    start: [133.80040024844365, 224.77646745024094, -0.2713121726082539]
    goal: [89.23870101863952, 138.1036425068914, 0.12053633796369079]
  - type: unicycle_first_order_0_sphere
    start: [83.29205490827695, 179.48315399260008, 1.1753876822234401]
    goal: [4.994211849718616, 153.24859924060047, -2.346973578920189]
  - type: unicycle_first_order_0_sphere
    start: [208.08629798072667, 12.672003082150287, 0.05079433099206998]
    goal: [167.32295913701012, 58.283678988732646, -1.4804045728252813]
  - type: unicycle_first_order_0_sphere
    start: [171.48337918401148, 164.64106204872587, -2.0557982154239802]
    goal: [39.56199938406417, 41.64651300920939, 1.0953036914092715]
  - type: unicycle_first_order_0_sphere
    start: [15.247074785339645, 1.0006127247955603, 3.1394037552156293]
    goal: [154.0730258569304, 15.299636119646637, -1.6641990162616453]
  - type: unicycle_first_order_0_sphere
    start: [6.966243442958036, 9.743724622403862, 1.498390020910568]
    goal: [156.4207065049605, 23.407744684174865, 2.7691943265514327]
  - type: unicycle_first_order_0_sphere
    start: [68.20387522009729, 121.01507826769466, 2.1215128748387206]
    goal: [107.14430289036505, 195.20620691947138, -1.7320794239712107]
  - type: unicycle_first_order_0_sphere
    start: [213.4629113198929, 160.64852789663843, 0.24667235348934113]
    goal: [160.0219013203043, 185.37305626291388, -2.6135811155820625]
  - type: unicycle_first_order_0_sphere
    start: [132.2543858792768, 12.998103066473117, -2.2030635166969157]
    goal: [199.1343964090976, 42.27210518835733, -1.3406772542773695]
  - type: unicycle_first_order_0_sphere
    start: [208.3772545511742, 28.23260294614242, 3.1143763686433585]
    goal: [84.05095732971108, 92.814772301884, -0.09349535681260646]
  - type: unicycle_first_order_0_sphere
    start: [47.139349230877556, 104.92211321315759, 2.3406553566698527]
    goal: [126.3268679876277, 48.88561264300392, 1.3883399425461374]
  - type: unicycle_first_order_0_sphere
    start: [28.2114728552142, 67.26900311031976, 0.6337529286560786]
    goal: [88.94595416070928, 129.34157539761625, 2.2006620501845617]
  - type: unicycle_first_order_0_sphere
    start: [189.496359808404, 45.403485259002345, 1.2639509685308417]
    goal: [121.09861953010466, 143.1866512121806, -1.7790925446913823]
  - type: unicycle_first_order_0_sphere
    start: [217.88662498504826, 23.891215636905926, 2.7242551759558387]
    goal: [101.67474631552554, 20.986303855170203, 0.5653476361891059]
  - type: unicycle_first_order_0_sphere
    start: [168.8399134473594, 42.06383883849243, -0.20042808884100483]
    goal: [219.81075777255785, 49.8544325454135, 2.22473314630858]
  - type: unicycle_first_order_0_sphere
    start: [172.51254370553363, 9.973459302869765, 1.4522321227856274]
    goal: [185.95123390944644, 7.0581163735557855, -1.9670811145446556]
  - type: unicycle_first_order_0_sphere
    start: [130.6296750597419, 22.05896791882588, 2.371084000820182]
    goal: [146.2201056199098, 36.86588761521126, -0.44941028671631456]
  - type: unicycle_first_order_0_sphere
    start: [144.786138965401, 77.64791294224699, -1.679803213333931]
    goal: [123.55607814708165, 80.82634068123586, 1.4177706873080593]
  - type: unicycle_first_order_0_sphere
    start: [100.90771080340544, 157.91398637860647, -0.2305366979225636]
    goal: [150.50174202896542, 173.1605178503324, 0.4060950528091025]
  - type: unicycle_first_order_0_sphere
    start: [117.66674779920473, 12.902812993058953, 1.0021522730818457]
    goal: [109.4663169090102, 128.26056302258468, 0.7067009845126617]
  - type: unicycle_first_order_0_sphere
    start: [232.07782707540701, 232.76203437272983, 0.1691461454350165]
    goal: [6.615378882253552, 133.90492326172125, -1.3471451502237977]
  - type: unicycle_first_order_0_sphere
    start: [103.21027887939388, 206.9385644593165, -2.8866883378581756]
    goal: [216.92913873299202, 176.5987336667812, -1.7562777763055795]
  - type: unicycle_first_order_0_sphere
    start: [118.97016348841093, 189.24395878879324, 1.348574184798541]
    goal: [71.14212613706445, 190.13406387754236, -0.08540717567424183]
  - type: unicycle_first_order_0_sphere
    start: [175.96366336704224, 136.8709238825476, 0.6526024940434345]
    goal: [140.65530872431478, 5.564767293795902, 0.35090622735361254]
  - type: unicycle_first_order_0_sphere
    start: [145.13346749915027, 145.5225047060792, 2.344413408631832]
    goal: [68.54300711323428, 117.18011601609122, 1.944130625389449]
  - type: unicycle_first_order_0_sphere
    start: [198.0686698285388, 209.44310272383606, -2.4553298197416726]
    goal: [31.664520672219943, 109.23916268014628, -2.407022144356286]
  - type: unicycle_first_order_0_sphere
    start: [228.15706870014276, 172.8919861795007, -0.9277635767803325]
    goal: [187.24695835635947, 119.88681204439993, 2.054843347469296]
  - type: unicycle_first_order_0_sphere
    start: [28.338860279345937, 182.887197275449, -0.17452013038825154]
    goal: [75.78826109817906, 55.16327894718957, -0.5720475657010637]
  - type: unicycle_first_order_0_sphere
    start: [219.40439469546737, 134.62221444767997, -0.6069356257344865]
    goal: [62.724478510008794, 171.03722909168155, -2.6203501779982425]
  - type: unicycle_first_order_0_sphere
    start: [126.6364919214201, 212.85923605376541, -1.1155275176325858]
    goal: [109.53940315472067, 222.13164119401813, -0.012711927243206578]
  - type: unicycle_first_order_0_sphere
    start: [61.01376803547152, 194.7160555638292, 0.22597619328264917]
    goal: [67.58565820173827, 219.84528289946994, -1.4732696248667174]
  - type: unicycle_first_order_0_sphere
    start: [115.20712088289051, 18.366223578188098, 2.1020406133656175]
    goal: [31.039619765697086, 112.6954009260733, -2.990603458613946]
  - type: unicycle_first_order_0_sphere
    start: [104.93961894690327, 222.6488045542691, 2.6630980506180846]
    goal: [94.70553388276716, 80.27362386186805, 2.794089503755667]
  - type: unicycle_first_order_0_sphere
    start: [151.17514920063013, 79.25857919784794, -1.3602106388605493]
    goal: [123.25330930278672, 173.6229749022198, -0.66100664830376]
  - type: unicycle_first_order_0_sphere
    start: [36.14506095814754, 100.20169148862182, 0.19444647848607133]
    goal: [87.4097564859169, 53.17683943185563, 1.3385004883981502]
  - type: unicycle_first_order_0_sphere
    start: [97.37609326141899, 198.24260385055953, 0.28141438753637926]
    goal: [121.5542188870966, 95.56410394551517, -2.664124280264099]
  - type: unicycle_first_order_0_sphere
    start: [227.497160716078, 137.38849860816606, -1.6962084718808779]
    goal: [44.77708687139908, 92.48170663306513, -0.6191119323777059]
  - type: unicycle_first_order_0_sphere
    start: [224.3384691871997, 134.09321622135369, -1.2307430667957746]
    goal: [26.433930038435655, 212.65580958810457, 0.015799858428763525]
  - type: unicycle_first_order_0_sphere
    start: [168.49068892841018, 25.610966087138582, -2.682086644563758]
    goal: [195.81354640319495, 105.03653008025165, 1.637886107428649]
  - type: unicycle_first_order_0_sphere
    start: [232.70158851378812, 215.0948971337245, 1.3818949858315124]
    goal: [78.30678052765154, 142.77988329017884, 1.2684458189928334]
  - type: unicycle_first_order_0_sphere
    start: [51.58371431822332, 201.40706030569999, 2.32966056623136]
    goal: [154.02489057605635, 4.056323412377384, -0.07420465897730155]
  - type: unicycle_first_order_0_sphere
    start: [25.252061439348992, 94.5684454772499, -1.8863068110451873]
    goal: [45.641885989191536, 143.6064646669936, 2.8417184745235193]
  - type: unicycle_first_order_0_sphere
    start: [57.213210513415696, 92.79114050356038, 2.8063673216344274]
    goal: [119.52029456597622, 192.48226435636354, -2.431433360039311]
  - type: unicycle_first_order_0_sphere
    start: [36.89268504120991, 36.64846069160305, -0.8709265204222856]
    goal: [202.0389067932951, 111.59346770794657, 2.1511073254313438]
  - type: unicycle_first_order_0_sphere
    start: [187.6338477259861, 185.00639988180941, 1.519033367262801]
    goal: [224.11373836618517, 219.41245235184334, -0.688784136688299]
  - type: unicycle_first_order_0_sphere
    start: [117.13691784434516, 71.00918053578532, 0.6270049774120481]
    goal: [131.80865663181754, 119.45913835406998, 0.13350532790157255]
  - type: unicycle_first_order_0_sphere
    start: [230.67267935892613, 43.53191612386779, -2.908032865521568]
    goal: [117.03609105946485, 223.32936835937969, 1.6857741314298726]
  - type: unicycle_first_order_0_sphere
    start: [57.733027508442476, 180.05400746431062, 2.3678971515225875]
    goal: [16.55100971936093, 42.99783819442589, -2.5483543555562695]
  - type: unicycle_first_order_0_sphere
    start: [12.56814977800435, 73.196576325427, -2.5574508478263818]
    goal: [184.06719631651123, 223.8888090672519, -0.24703884547882282]
  - type: unicycle_first_order_0_sphere
    start: [121.39260999986442, 190.83737655667102, -3.0878715915465684]
    goal: [189.67024604205525, 125.93667910316928, -0.8646032471246561]
  - type: unicycle_first_order_0_sphere
    start: [201.38837773897203, 23.9706698459966, 2.7063793960574296]
    goal: [205.4901804294374, 119.91777910901027, 0.15162478711653105]
  - type: unicycle_first_order_0_sphere
    start: [9.621472114539896, 15.921880766386261, -0.939929026558108]
    goal: [60.20614254797901, 44.205606327774056, -2.9224374656917647]
  - type: unicycle_first_order_0_sphere
    start: [152.23923911516593, 57.58754382311686, 3.031959430473276]
    goal: [41.44787054457542, 121.26859602622189, 0.604725763235106]
  - type: unicycle_first_order_0_sphere
    start: [23.615067523094215, 19.553834565110435, 2.0726370862274957]
    goal: [92.64388687758095, 56.254628827895274, 1.7285905828372368]
  - type: unicycle_first_order_0_sphere
    start: [219.55833396148662, 138.9061571769698, 1.4441213714350907]
    goal: [182.82976482095665, 63.33751886281574, -1.9619092860472402]
  - type: unicycle_first_order_0_sphere
    start: [187.12059605373963, 193.94038453758725, 2.412856850773699]
    goal: [67.00990812579009, 42.601168492034375, 0.9347180729022027]
  - type: unicycle_first_order_0_sphere
    start: [98.80444070793479, 30.878943208484916, -0.2555449402423289]
    goal: [144.53422936011944, 144.68365298330846, 0.18791989788500674]
  - type: unicycle_first_order_0_sphere
    start: [1.5616309155643122, 196.43405845330943, -2.7365377231169794]
    goal: [121.52942875591813, 53.428953923433625, -2.66357577945339]
  - type: unicycle_first_order_0_sphere
    start: [116.7953889117067, 65.6816634056013, -2.662059259239362]
    goal: [167.88858216822078, 132.97799901792735, 0.3200218719446575]
  - type: unicycle_first_order_0_sphere
    start: [154.95917746421406, 207.94643276943373, 2.128442434522695]
    goal: [97.80492734341081, 168.26878075522515, -0.8060967524124409]
  - type: unicycle_first_order_0_sphere
    start: [58.98431206832813, 76.56053616130443, -2.6078341254653936]
    goal: [136.42738058436908, 19.928422223960386, 1.407680979794991]
  - type: unicycle_first_order_0_sphere
    start: [201.7087507498891, 206.31354521061976, 2.128940796741891]
    goal: [5.126816383300614, 211.48722508939778, -1.1267560676525386]
  - type: unicycle_first_order_0_sphere
    start: [126.34265810271089, 143.92730375870158, -1.7101367590217507]
    goal: [192.33869690359913, 81.54455677683795, -2.1275068934428756]
  - type: unicycle_first_order_0_sphere
    start: [134.6421621462942, 109.25781854290192, 2.133499315161056]
    goal: [140.38779112829496, 199.9307259997527, 2.370224700903954]
  - type: unicycle_first_order_0_sphere
    start: [57.73695810336406, 120.72207911008198, -1.3645177643128195]
    goal: [21.433729369869987, 203.76427050269, -1.6126853339263714]
  - type: unicycle_first_order_0_sphere
    start: [196.767345563536, 39.82309765396335, 1.1084116197280913]
    goal: [177.9513855409502, 121.85290954261903, 0.6412420522452651]
  - type: unicycle_first_order_0_sphere
    start: [196.37943492942256, 131.10946659609266, 0.4246288871863899]
    goal: [15.095882294088327, 158.98556371846757, -0.5981665326297612]
  - type: unicycle_first_order_0_sphere
    start: [40.0223915375354, 189.34607383694214, -3.0916089679320486]
    goal: [227.53260338737593, 33.90518980317762, -1.5051493511768361]
  - type: unicycle_first_order_0_sphere
    start: [127.20428534391614, 187.69099462427226, 0.6979162116524242]
    goal: [195.4135488484615, 11.136961022235957, 1.5260079437790361]
  - type: unicycle_first_order_0_sphere
    start: [99.64356356978388, 45.919686417962986, -2.1598660094390714]
    goal: [96.43623802547316, 15.301259424178157, -2.6982361501918426]
  - type: unicycle_first_order_0_sphere
    start: [114.29794268959982, 207.55104549006248, 0.8734109014120683]
    goal: [78.35358589384593, 138.90933179455413, 1.590689840486574]
  - type: unicycle_first_order_0_sphere
    start: [53.358806815038875, 86.24275909322456, 2.080961776781529]
    goal: [107.64268285445279, 228.3125724358071, 2.9149694612140715]
  - type: unicycle_first_order_0_sphere
    start: [96.67721701812408, 114.5901424837394, 3.0908068290216972]
    goal: [57.3607161958891, 139.97146972753845, -1.275992047769663]
  - type: unicycle_first_order_0_sphere
    start: [152.40354164645586, 111.54981551861337, -0.9417007936780624]
    goal: [190.29562967162715, 140.64726154298262, -0.5627664799327654]
  - type: unicycle_first_order_0_sphere
    start: [218.8563052176004, 57.02578093513883, 0.573832810482362]
    goal: [158.41706857677406, 149.10675572480636, 1.1254536212127508]
  - type: unicycle_first_order_0_sphere
    start: [159.79273506624634, 65.92673065556752, 1.7060267554563096]
    goal: [121.74598976034518, 135.3118393843375, -1.0887296340355066]
  - type: unicycle_first_order_0_sphere
    start: [105.58186067122193, 139.25117073203322, 3.1135836071872767]
    goal: [92.8717451967517, 93.32437490972059, 2.418644772359455]
  - type: unicycle_first_order_0_sphere
    start: [135.79825577757435, 88.38273097248431, 2.0054176044625986]
    goal: [223.58189804936276, 20.369613353862682, -1.3615369594844422]
  - type: unicycle_first_order_0_sphere
    start: [185.02012672295052, 40.66916427216612, -2.7728941615305747]
    goal: [79.96115334364555, 113.88933296867762, -2.719059426174029]
  - type: unicycle_first_order_0_sphere
    start: [70.05403734456624, 5.8093156306710485, 0.7033265751696294]
    goal: [181.16546187272024, 74.44301316047107, -1.4278281457063282]
  - type: unicycle_first_order_0_sphere
    start: [201.3247923288361, 28.478441483303882, -1.6229675761661353]
    goal: [75.60656465646592, 220.56856417475268, 3.0753165246935463]
  - type: unicycle_first_order_0_sphere
    start: [193.73197904443634, 24.541515048811895, -0.8050647459089992]
    goal: [216.32915508211525, 222.77574074948708, 2.5427670364633164]
  - type: unicycle_first_order_0_sphere
    start: [44.323366719505735, 140.127054900155, -0.8719266370560184]
    goal: [194.23771080575074, 135.002525512166, -0.7278820493499043]
  - type: unicycle_first_order_0_sphere
    start: [164.76631720320447, 199.36308825308322, 1.8746434586218328]
    goal: [176.4494156340554, 167.71489365515106, 0.2749020221557026]
  - type: unicycle_first_order_0_sphere
    start: [198.0270874361501, 91.00524418398247, 2.4479397990030884]
    goal: [94.9357333518084, 123.26888247085226, 3.014425380837703]
  - type: unicycle_first_order_0_sphere
    start: [44.443573579365456, 151.33866746954828, 2.8899603540443604]
    goal: [159.08573530942624, 114.59478171844943, 0.1258644285128394]
  - type: unicycle_first_order_0_sphere
    start: [100.62274009691146, 44.68691072633137, -0.0024749826505825467]
    goal: [206.26928593778908, 92.45209999528537, -2.3162458516133206]
  - type: unicycle_first_order_0_sphere
    start: [115.5153093987057, 140.40093608543756, 0.361909782869811]
    goal: [210.04327768752165, 68.95775295004636, -0.14267359947450542]
  - type: unicycle_first_order_0_sphere
    start: [105.36249101645586, 147.34143488504412, 2.6781346258146463]
    goal: [232.96545346358573, 133.93424774463006, -0.22913790663095135]
  - type: unicycle_first_order_0_sphere
    start: [121.8080843989051, 89.23558316051604, 0.7409681671007622]
    goal: [185.11096514486843, 194.57444319103627, 2.6156736265358314]
  - type: unicycle_first_order_0_sphere
    start: [18.063689076437864, 145.31780684603757, 0.5368832463723212]
    goal: [202.7526925981945, 138.35924564223956, 0.029578388083170815]
  - type: unicycle_first_order_0_sphere
    start: [149.1582296572822, 222.9949470591598, 2.731663797534509]
    goal: [45.06810859981233, 128.5810137785878, 2.3440219535373377]
  - type: unicycle_first_order_0_sphere
    start: [90.6746693098164, 79.22140211528878, -2.259288369175113]
    goal: [156.04307006093717, 111.80688200417755, 2.2938168222300517]
  - type: unicycle_first_order_0_sphere
    start: [165.0819548246541, 82.04638032012093, -1.166101065568881]
    goal: [67.19971072940646, 111.06687486671143, 1.918862216402223]
  - type: unicycle_first_order_0_sphere
    start: [0.7132594544560463, 127.22465789111654, -2.533344489096365]
    goal: [73.81291677409133, 108.7539785299379, 2.7814724528373747]
  - type: unicycle_first_order_0_sphere
    start: [206.3529515984555, 125.09697352678111, 2.361296966225801]
    goal: [70.38433518631994, 232.3022473878609, 3.031480883379361]
  - type: unicycle_first_order_0_sphere
    start: [130.53590284334905, 79.8575891736493, -1.9365629647325917]
    goal: [41.2887321417684, 223.33541432326015, 2.162991566008597]
  - type: unicycle_first_order_0_sphere
    start: [55.31948997344356, 232.9293298852332, 1.7202542968662993]
    goal: [46.68057664250421, 177.45017185163516, -1.6254616927003613]
  - type: unicycle_first_order_0_sphere
    start: [47.46080459691984, 100.48763982722448, -2.6163455930439725]
    goal: [217.01158980872714, 45.08952122076023, -0.8119792733233893]
  - type: unicycle_first_order_0_sphere
    start: [57.851314450049614, 19.91855897476337, -0.8369715344829567]
    goal: [75.88231098189513, 140.22870486563332, -0.9291077509404841]
  - type: unicycle_first_order_0_sphere
    start: [228.4612018279834, 52.38198056204763, -1.5423111327674315]
    goal: [230.85733074850322, 12.820985505559682, 3.019790834587077]
  - type: unicycle_first_order_0_sphere
    start: [206.3823443515464, 146.43835714302574, 1.1372695013707306]
    goal: [101.07635305141152, 59.49012117932888, 1.2120793453865604]
  - type: unicycle_first_order_0_sphere
    start: [128.5782873899278, 171.11331988577425, 2.6100016538375446]
    goal: [37.70358739144106, 201.34407568753605, 2.21601759039393]
  - type: unicycle_first_order_0_sphere
    start: [212.25718547163393, 150.86287525238976, 2.5730411167936404]
    goal: [64.14416299765989, 60.24486340043066, -2.6140687379622385]
  - type: unicycle_first_order_0_sphere
    start: [27.27612638590749, 188.68762441897042, 0.4246747607202468]
    goal: [12.047025417788216, 21.850328361613855, -0.5996363470681763]
  - type: unicycle_first_order_0_sphere
    start: [52.852138705401416, 216.33519072560037, 0.36225239076881577]
    goal: [118.9433116631233, 163.78796448485812, 2.1769701476151146]
  - type: unicycle_first_order_0_sphere
    start: [171.95840970057594, 222.9861446616028, -2.9773492689250953]
    goal: [192.26830671039986, 10.987959303780483, 0.9618993091783423]
  - type: unicycle_first_order_0_sphere
    start: [155.14451357301834, 153.3994917579832, -0.2269149702978983]
    goal: [70.50914695072893, 100.99444385834252, -0.9699489449697776]
  - type: unicycle_first_order_0_sphere
    start: [35.872765650008795, 142.30944415649182, -0.3317944739504681]
    goal: [119.46756512800222, 123.51768171816748, 1.7432858881775006]
  - type: unicycle_first_order_0_sphere
    start: [8.785750323951333, 54.791021264406815, 0.600795070926476]
    goal: [22.901159138536084, 229.45484006944812, 0.6230154838202155]
  - type: unicycle_first_order_0_sphere
    start: [199.6260786247661, 43.79648277298753, -1.1101955513422501]
    goal: [226.32045318357052, 153.83097408186597, -1.9674480874836444]
  - type: unicycle_first_order_0_sphere
    start: [184.5853882439215, 208.71652663715756, 0.5665181970997226]
    goal: [144.26913832433877, 196.25593455465815, -1.002621352523668]
  - type: unicycle_first_order_0_sphere
    start: [188.40700832645288, 114.07393434568475, 1.2763635740849208]
    goal: [157.38585624162968, 57.9397755235206, -1.1335426549267056]
  - type: unicycle_first_order_0_sphere
    start: [111.27241352823141, 158.35938768186517, 1.1908058580178578]
    goal: [110.42060188488819, 47.33035161341477, -3.113274729575125]
  - type: unicycle_first_order_0_sphere
    start: [38.85879413396444, 142.09744837405592, 2.9209219179605306]
    goal: [207.35847081732916, 5.799760192387663, 2.723419574165037]
  - type: unicycle_first_order_0_sphere
    start: [152.59013151781883, 76.25102823353686, 2.7222288360551365]
    goal: [29.2628206998864, 37.71694998361558, 0.9310919967476403]
  - type: unicycle_first_order_0_sphere
    start: [81.68698020830834, 192.36094159420566, -1.9895337535414803]
    goal: [163.2444131817689, 42.33086154872016, 2.5409901470036313]
  - type: unicycle_first_order_0_sphere
    start: [48.78147787190844, 38.776839533591065, -2.9384870211913046]
    goal: [147.54669567714632, 49.58623625924895, -2.766290982233303]
  - type: unicycle_first_order_0_sphere
    start: [231.34504848320833, 33.85221719208153, 2.841722132854531]
    goal: [140.87284424430513, 136.43909340434712, -0.4897810247458536]
  - type: unicycle_first_order_0_sphere
    start: [122.00529600906414, 146.75705529026675, 1.8524988107558444]
    goal: [82.2422324278809, 106.28006536401621, -1.883692821951831]
  - type: unicycle_first_order_0_sphere
    start: [174.77500311185526, 207.35494786743342, -3.0035090077990976]
    goal: [220.82310036334522, 144.2781054823401, -1.7669446076409527]
  - type: unicycle_first_order_0_sphere
    start: [210.98863086111848, 103.07497624668267, -0.4374644672554151]
    goal: [51.954832593172604, 98.79749701588732, 1.7514783120739672]
  - type: unicycle_first_order_0_sphere
    start: [118.21341741043823, 186.44630417000323, 0.9695985176789081]
    goal: [85.1519920457236, 56.24842792077473, 2.6665974670623376]
  - type: unicycle_first_order_0_sphere
    start: [13.205822576851245, 172.84415048731617, 0.5111185027830576]
    goal: [40.90699874237289, 83.25225636810467, 1.7503681636212196]
  - type: unicycle_first_order_0_sphere
    start: [120.00794407526675, 130.9679529196731, 0.3489728499812985]
    goal: [150.37496788778785, 143.69202877636246, -0.17179416869180741]
  - type: unicycle_first_order_0_sphere
    start: [162.60857024647405, 219.44466766298385, 0.0351901986364509]
    goal: [190.808072328473, 148.83057731496615, 1.5549380414050464]
  - type: unicycle_first_order_0_sphere
    start: [139.64978807490692, 187.73943995775718, -2.328162032798507]
    goal: [201.4744935338612, 99.62133596040455, -2.9357241629209625]
  - type: unicycle_first_order_0_sphere
    start: [120.9506129696777, 56.862931076033526, -0.5074796413603968]
    goal: [152.2787633122675, 111.6676494356018, -2.6441827750649747]
  - type: unicycle_first_order_0_sphere
    start: [93.33772654678829, 228.3665142060839, 1.4621383093881128]
    goal: [67.99965073186611, 218.54022421895408, -0.49892267405896407]
  - type: unicycle_first_order_0_sphere
    start: [13.591210599296595, 114.02956105475026, 0.6407171015050288]
    goal: [203.20677065907051, 122.93324787023438, -0.2769709376178189]
  - type: unicycle_first_order_0_sphere
    start: [210.46720360389472, 131.8766543128232, -2.415627295810453]
    goal: [152.8053641296588, 59.36731804766199, -2.875464862132519]
  - type: unicycle_first_order_0_sphere
    start: [215.10885829650795, 29.944064574965935, -0.38494773213064803]
    goal: [57.334632991293496, 227.21636531330333, -1.6935504072859637]
  - type: unicycle_first_order_0_sphere
    start: [30.21122197663263, 23.648894425679735, 1.201191458363433]
    goal: [117.13368181187019, 17.450167803610515, 2.9296971686586346]
  - type: unicycle_first_order_0_sphere
    start: [85.10994523178755, 8.075608959428596, 0.6836049816990148]
    goal: [162.11232675009305, 141.80653789060676, 2.8194274227135727]
  - type: unicycle_first_order_0_sphere
    start: [114.88460441724396, 211.35090578763456, -1.9973349097042652]
    goal: [227.09346967477677, 64.17271715030539, 0.3424015575674768]
  - type: unicycle_first_order_0_sphere
    start: [35.44834874769959, 23.5493136161616, 1.342046595199914]
    goal: [214.58191402073558, 78.02948212415953, -0.08571795739996713]
  - type: unicycle_first_order_0_sphere
    start: [38.94876274354846, 217.19630015222157, -1.8520790976475476]
    goal: [146.61256196312362, 182.18656614874155, -2.4688103527878194]
  - type: unicycle_first_order_0_sphere
    start: [10.76656939023901, 232.20503586500547, 1.5505054944969094]
    goal: [153.2945228916833, 176.37357688456757, 0.020316400857918637]
  - type: unicycle_first_order_0_sphere
    start: [197.96332738910434, 28.12829703581378, 0.00021963077258302377]
    goal: [133.8261496093106, 199.73677142150424, 0.8685150666042043]
  - type: unicycle_first_order_0_sphere
    start: [123.0396957818133, 13.209449423599587, 0.029986706050479484]
    goal: [6.612068292697049, 132.9628534829198, -0.3251102987916963]
  - type: unicycle_first_order_0_sphere
    start: [193.35939366719717, 206.33773685014913, 0.310166238220861]
    goal: [39.94175769653609, 118.44573506413305, -1.477811432149104]
  - type: unicycle_first_order_0_sphere
    start: [174.76489414466414, 199.91964941569535, 2.8384607232542374]
    goal: [37.63654311399729, 143.97121306384227, -2.9467538077208957]
  - type: unicycle_first_order_0_sphere
    start: [180.3321699243009, 211.12614612305975, -0.2697198680308164]
    goal: [77.81382644511692, 16.630649819567942, -1.3927042356566064]
  - type: unicycle_first_order_0_sphere
    start: [92.79208247322325, 168.12929432279432, -2.6129040211359262]
    goal: [123.13765682588357, 25.71478319096473, 2.985596065486291]
  - type: unicycle_first_order_0_sphere
    start: [162.5967130124314, 37.72648806001679, -0.20250841518088025]
    goal: [219.76744302826802, 174.38871416413636, -2.8049391195071256]
  - type: unicycle_first_order_0_sphere
    start: [49.26220764727247, 70.02003631680265, 0.441136770597093]
    goal: [162.78265461169386, 72.47484539631829, -2.7656293194584136]
  - type: unicycle_first_order_0_sphere
    start: [181.62139214088464, 180.84265447308505, -1.0902842414296288]
    goal: [133.53007779668633, 13.764654247083666, -1.0989026199489431]
  - type: unicycle_first_order_0_sphere
    start: [145.7520477678522, 221.1853359099893, -0.06603681314900767]
    goal: [76.95961285405991, 88.74612927586988, 2.331485784407512]
  - type: unicycle_first_order_0_sphere
    start: [170.18854676054696, 187.81884446649727, 0.7859847104055033]
    goal: [107.3648547067317, 74.53266073297414, 2.1494080539803297]
  - type: unicycle_first_order_0_sphere
    start: [163.97544978430707, 211.38978501891918, -2.895132760427509]
    goal: [221.34727953147342, 31.51604312214729, 1.405992020351154]
  - type: unicycle_first_order_0_sphere
    start: [170.45972933383493, 179.94013358028946, 2.4655910813070285]
    goal: [199.8863011596432, 62.878879436500796, 0.23214950574819992]
  - type: unicycle_first_order_0_sphere
    start: [21.50641824899029, 181.500834917264, -1.5781176280493143]
    goal: [169.40248130957062, 164.91807613654, 1.5884059839949805]
  - type: unicycle_first_order_0_sphere
    start: [132.71514527472195, 219.4712397182301, 0.512198674936085]
    goal: [185.34457822494153, 139.77112948768013, -1.0850382399278078]
  - type: unicycle_first_order_0_sphere
    start: [220.12608609073737, 213.33856784332806, -2.2790989958260695]
    goal: [66.1075974303288, 28.796041610990006, 3.1409750934810443]
  - type: unicycle_first_order_0_sphere
    start: [31.715908911363243, 107.60637556822316, -1.923484087337376]
    goal: [189.4021303025797, 13.153335610367948, -1.2694604945352024]
  - type: unicycle_first_order_0_sphere
    start: [31.32552316626407, 163.03976712757773, 2.8665912057954914]
    goal: [219.85940681034384, 89.90755723256814, -2.391078795257757]
  - type: unicycle_first_order_0_sphere
    start: [170.4831928096095, 57.73860592696842, -0.9961219707498863]
    goal: [159.86775450472604, 133.46648255281096, 2.6597811913719296]
  - type: unicycle_first_order_0_sphere
    start: [164.58151536583586, 91.82057504978377, -0.7614784025779149]
    goal: [192.2780091069316, 44.85803141949962, 1.9388934713407986]
  - type: unicycle_first_order_0_sphere
    start: [53.91859714342104, 232.4589987790548, 1.3495550138804147]
    goal: [109.77080262475306, 124.95850063652168, 0.4402659237048696]
  - type: unicycle_first_order_0_sphere
    start: [18.69845148103381, 31.615386995132244, 1.4227579961344876]
    goal: [125.9602664140712, 55.784807335819075, 1.6032878044942835]
  - type: unicycle_first_order_0_sphere
    start: [19.523353339675843, 218.53397510626232, -1.594286734743211]
    goal: [208.70362147981118, 175.18808379725888, 1.991386388212086]
  - type: unicycle_first_order_0_sphere
    start: [114.06232041023003, 107.3703209041021, 2.9406165406108276]
    goal: [199.49765362341668, 33.352004679290204, -0.7474349231863218]
  - type: unicycle_first_order_0_sphere
    start: [169.23728116948124, 45.526808246591216, -2.788581877290776]
    goal: [170.59572988703147, 64.32068041829736, -0.23869478322380244]
  - type: unicycle_first_order_0_sphere
    start: [131.5328028267729, 121.64698566216744, 0.15966342501660913]
    goal: [67.04830637751797, 106.7646749927349, 1.4061065098444514]
  - type: unicycle_first_order_0_sphere
    start: [142.0982239016812, 99.70490446067889, -2.3150751578904543]
    goal: [174.62617626993674, 140.91143096862214, 2.1659637088845667]
  - type: unicycle_first_order_0_sphere
    start: [111.81811441479917, 118.38079559375115, -2.8686264635964]
    goal: [157.97597319050865, 41.10781800015062, -1.7299938030414805]
  - type: unicycle_first_order_0_sphere
    start: [5.978141011218481, 94.42274492919195, 1.5372206086925724]
    goal: [159.34872292843525, 138.1982886063814, -0.3148874507479382]
  - type: unicycle_first_order_0_sphere
    start: [20.589370569451436, 124.48071593773429, 0.3687130703221788]
    goal: [11.342728051111623, 231.5880255517001, 1.4860863437115555]
  - type: unicycle_first_order_0_sphere
    start: [33.21299531558942, 167.4368309367789, 0.11367102967457399]
    goal: [53.52450305719597, 158.7966236044438, -1.6928138852137982]
  - type: unicycle_first_order_0_sphere
    start: [99.51080611988307, 120.76312200286492, 1.6138503298607452]
    goal: [201.22987065944326, 156.98126543487373, 1.1775352499063612]
  - type: unicycle_first_order_0_sphere
    start: [224.08884681073044, 170.74514340971652, -1.2008281289336689]
    goal: [221.98059043714326, 158.53617289457324, 1.250248720103217]
  - type: unicycle_first_order_0_sphere
    start: [6.89654790228634, 149.5932823248438, -1.0276830546988966]
    goal: [207.57658688724223, 57.23683433786408, 2.8631467596912863]
  - type: unicycle_first_order_0_sphere
    start: [14.742798775037757, 83.10656223777798, -1.7595512869826284]
    goal: [82.48991624144452, 53.816362397143415, 1.0746080453129192]
  - type: unicycle_first_order_0_sphere
    start: [223.27030502271302, 103.35726786828062, 1.8378602255888907]
    goal: [97.61350984195886, 79.65353961037285, -2.4183820988108806]
  - type: unicycle_first_order_0_sphere
    start: [103.10550573396958, 43.63172742041142, 2.4583437822911627]
    goal: [128.94683752756092, 55.86653124641536, -2.880006761212739]
  - type: unicycle_first_order_0_sphere
    start: [102.54356241303472, 38.70048629432864, -1.942606027456777]
    goal: [93.20006028531512, 89.10761839290561, 2.8394692734322744]
  - type: unicycle_first_order_0_sphere
    start: [120.67211431726398, 203.08298736640322, 1.2385955200648642]
    goal: [58.071519424732784, 81.46506125467235, 2.5226684391736383]
  - type: unicycle_first_order_0_sphere
    start: [200.3009252284483, 185.0152382614703, 0.2765545902850768]
    goal: [201.39186578652735, 42.59207513891442, 0.31484967321934754]
  - type: unicycle_first_order_0_sphere
    start: [217.1066326229083, 200.2295842475277, 2.984031408893471]
    goal: [110.12555025956947, 123.52104130206241, -1.858631017654769]
  - type: unicycle_first_order_0_sphere
    start: [84.57121140366142, 167.2406013973669, -2.4395878717921633]
    goal: [232.9178365427786, 3.3190943703438784, 0.09652908818088024]
  - type: unicycle_first_order_0_sphere
    start: [12.537289201016913, 45.28867148684148, -0.5581647725290093]
    goal: [69.06315728611176, 126.9430173209894, -1.870159278219769]
  - type: unicycle_first_order_0_sphere
    start: [67.50834977230649, 146.38789732421887, 0.5321560710425683]
    goal: [202.59585599524618, 90.76530694687264, 1.1130073368191686]
  - type: unicycle_first_order_0_sphere
    start: [133.36530839956836, 13.243908751031356, -0.22796649909010247]
    goal: [132.28898687191045, 187.1322507358933, 1.5926957679707616]
  - type: unicycle_first_order_0_sphere
    start: [180.49634304230844, 49.03262776802876, 3.114794847272469]
    goal: [157.72005657920033, 146.9654095859442, 1.561859791176377]
  - type: unicycle_first_order_0_sphere
    start: [45.24687154134272, 93.2420289873553, -2.430591925015138]
    goal: [135.4641438284248, 179.60351803095844, 0.23491464338769807]
  - type: unicycle_first_order_0_sphere
    start: [100.03300400537582, 95.27352164960371, 1.7126020921713971]
    goal: [221.7779145353569, 96.86632485146166, -1.2526284740713136]
  - type: unicycle_first_order_0_sphere
    start: [114.42524359251188, 121.97296021779293, -2.6214210829607065]
    goal: [142.49096163786973, 200.6594408105817, -2.324336190331464]
  - type: unicycle_first_order_0_sphere
    start: [32.25110491111821, 146.1207052680546, -1.1723044040468253]
    goal: [15.96676830109037, 144.48492859261066, 1.4527126142348665]
  - type: unicycle_first_order_0_sphere
    start: [46.142389522866196, 73.36166095105227, -0.4102394486163101]
    goal: [165.78825959309958, 93.90068838644859, -2.9184838398210013]
  - type: unicycle_first_order_0_sphere
    start: [193.40500844398414, 158.6800810703346, -2.436610693586693]
    goal: [89.4432690296085, 103.02368417667407, 0.7281743787803521]
  - type: unicycle_first_order_0_sphere
    start: [15.96415407230919, 143.3668806850224, -0.47041343831726934]
    goal: [183.27044113479894, 162.53842757174343, 1.765729216949464]
  - type: unicycle_first_order_0_sphere
    start: [183.16599515106657, 104.37823896540529, -0.243842297437598]
    goal: [126.1532912757985, 77.1310609956624, -2.707731228563911]
  - type: unicycle_first_order_0_sphere
    start: [174.30484125242174, 224.6436651142079, 1.496380064130423]
    goal: [86.27984378607685, 143.99889143574066, 1.6754276829725638]
  - type: unicycle_first_order_0_sphere
    start: [210.76903098264322, 228.75897692947794, -1.2161034060574256]
    goal: [162.29966394445412, 127.4849868987952, -2.7241322078184718]
  - type: unicycle_first_order_0_sphere
    start: [74.77673961157417, 186.8433410820695, 1.4130119961715053]
    goal: [114.36573286511012, 106.46562332388825, -0.288986388627134]
  - type: unicycle_first_order_0_sphere
    start: [93.21562073343306, 12.280284563134268, -1.9517835648606103]
    goal: [50.82021689467062, 114.81060369826807, 1.0910632172166501]
  - type: unicycle_first_order_0_sphere
    start: [96.10585504301108, 24.604755355437756, 2.0750479733018006]
    goal: [6.631039325708911, 94.02046244534124, 0.6390365954436987]
  - type: unicycle_first_order_0_sphere
    start: [58.245768864214625, 143.7237960105107, 1.3829707683142596]
    goal: [27.01201149657863, 3.917265024267338, -2.8109731026080973]
  - type: unicycle_first_order_0_sphere
    start: [223.66552699527125, 223.48129579841392, 2.1442685160893644]
    goal: [86.63045919281325, 199.5668972034739, 2.6256206325313656]
  - type: unicycle_first_order_0_sphere
    start: [187.31313745008646, 141.65923971604212, 1.8831460369920423]
    goal: [155.4465003205646, 94.37338301204252, -0.8447691479716042]
  - type: unicycle_first_order_0_sphere
    start: [56.72599952210182, 10.868678143945289, 3.0026520046975076]
    goal: [53.888851472551174, 88.29924520281067, 0.8629851320654174]
  - type: unicycle_first_order_0_sphere
    start: [204.49222909848243, 69.14762761555673, -0.13999359870396733]
    goal: [181.33607724445113, 207.8324198917414, 2.356896439433142]
  - type: unicycle_first_order_0_sphere
    start: [208.30095444470317, 129.94765906617397, -2.0191371703576944]
    goal: [104.6272158657108, 69.95643363356713, -1.8450540170428367]
  - type: unicycle_first_order_0_sphere
    start: [65.22046446663173, 48.31012546500948, -2.1921635173196705]
    goal: [202.23016904604418, 72.06793174660235, 0.34902499150754007]
  - type: unicycle_first_order_0_sphere
    start: [93.4325086139659, 108.21490150069357, 1.7023122678351363]
    goal: [20.523903720162544, 42.41008697266481, -2.8148883178310973]
  - type: unicycle_first_order_0_sphere
    start: [1.0134322130553437, 119.52617342478635, 1.870593130967948]
    goal: [52.714551158735205, 204.1586101639959, 3.085627390782723]
  - type: unicycle_first_order_0_sphere
    start: [118.75765075157369, 158.87091078868949, 1.726224720722266]
    goal: [116.82182438732623, 209.01208226488174, 1.2812242340550775]
  - type: unicycle_first_order_0_sphere
    start: [62.79230758891962, 24.931925071308015, 1.5795242020858664]
    goal: [45.351887447392926, 45.958021654009926, 2.0233261008090775]
  - type: unicycle_first_order_0_sphere
    start: [73.41333309187699, 49.880076839157724, 0.1325589564706302]
    goal: [169.68632002100875, 139.55001431314932, 0.16744061128855803]
  - type: unicycle_first_order_0_sphere
    start: [145.88675752463104, 101.67615158978647, 3.043632130456885]
    goal: [74.41470441781068, 228.4027500037765, -1.6019860182580579]
  - type: unicycle_first_order_0_sphere
    start: [117.05161060135451, 229.94216346153695, 2.6702514051124755]
    goal: [83.2702614019603, 223.10225824297567, -2.350663898961497]
  - type: unicycle_first_order_0_sphere
    start: [114.63767673411536, 104.85515879537365, -1.6565540883867995]
    goal: [88.27265922039048, 199.94235366513573, -2.83862781798014]
  - type: unicycle_first_order_0_sphere
    start: [218.50625349771002, 32.47099459332095, -1.3490575040129749]
    goal: [52.93521205801277, 21.2517400927869, -2.348769146758793]
  - type: unicycle_first_order_0_sphere
    start: [0.8321841244433248, 231.93920286814932, 2.125864246539604]
    goal: [168.5787561591424, 201.18732561129522, -2.359741963749463]
  - type: unicycle_first_order_0_sphere
    start: [57.86104475905219, 27.387947690605102, 1.9282998452427957]
    goal: [168.52207741567665, 41.05006763168405, 2.1399153182891073]
  - type: unicycle_first_order_0_sphere
    start: [119.74522718053969, 92.6675400568887, -2.3439101724057023]
    goal: [38.25194694916762, 58.443991665171744, -3.0376004597582655]
  - type: unicycle_first_order_0_sphere
    start: [27.770070125135533, 209.7547367743296, 1.063141215346648]
    goal: [225.48250579351037, 40.988033856591976, -2.6050451924496656]
  - type: unicycle_first_order_0_sphere
    start: [224.9228331335168, 152.04553743912123, 2.221675063463965]
    goal: [67.60428227851439, 94.7077998349074, 0.7302239371412202]
  - type: unicycle_first_order_0_sphere
    start: [81.90432165351451, 52.9601725627198, 0.1977677215907283]
    goal: [79.31522278511224, 39.48534991129721, 0.82340850027063]
  - type: unicycle_first_order_0_sphere
    start: [121.5102409576585, 59.33076231154463, 2.7347641514089718]
    goal: [27.823735897640912, 24.56718135799911, 1.0946440011662855]
  - type: unicycle_first_order_0_sphere
    start: [62.0900325634725, 227.3179390718585, 1.7851889175417552]
    goal: [8.037038509480617, 97.96843634917221, 0.5294278972537816]
  - type: unicycle_first_order_0_sphere
    start: [27.50132283817531, 231.5222430047263, -2.030336266491961]
    goal: [182.81812005843022, 154.40861619185733, -2.976270771294735]
  - type: unicycle_first_order_0_sphere
    start: [151.15603005198844, 4.9279696084617255, -1.4682162359068076]
    goal: [22.025784520135755, 112.9236525599121, 0.5284744636242511]
  - type: unicycle_first_order_0_sphere
    start: [207.966699079968, 197.58847161375124, 1.6456902825269966]
    goal: [72.58377457114764, 230.01217381408884, -0.7680217497919437]
  - type: unicycle_first_order_0_sphere
    start: [54.75659206998138, 153.19975124042594, 1.602692063548325]
    goal: [103.06638918072005, 38.121556582472664, -1.4886671944685381]
  - type: unicycle_first_order_0_sphere
    start: [146.68555423549637, 147.5292833684036, -0.0906216084470226]
    goal: [80.67052525670282, 122.44591559837818, 1.4737553267719212]
  - type: unicycle_first_order_0_sphere
    start: [193.05279166344064, 150.28662756594005, -2.195562349557606]
    goal: [29.236096309935967, 79.59747496599401, -0.4412738140955508]
  - type: unicycle_first_order_0_sphere
    start: [4.896173316091509, 210.07430472570792, 1.4309517553780084]
    goal: [197.24417393419233, 47.57795793158866, -0.6136089276193517]
  - type: unicycle_first_order_0_sphere
    start: [76.82533170296762, 64.1970749902369, 2.5518770049174044]
    goal: [143.68346179925206, 164.71033526572106, 0.6033983660954654]
  - type: unicycle_first_order_0_sphere
    start: [141.35586243190653, 142.96529118332322, 2.2337051963195895]
    goal: [156.42444107472804, 179.6229397084656, 1.9719520297259834]
  - type: unicycle_first_order_0_sphere
    start: [153.52727428934602, 143.718454034623, -1.0205296415199605]
    goal: [17.77738944298437, 205.41310880984773, -1.8085360253943183]
  - type: unicycle_first_order_0_sphere
    start: [220.85224355049652, 5.743230794195046, 2.5651588915672328]
    goal: [73.3484895861979, 13.363227178059995, 0.8320528930707525]
  - type: unicycle_first_order_0_sphere
    start: [138.2348676914082, 193.5844629574954, 1.8766897298304057]
    goal: [204.1122533344884, 130.32815617311266, -0.6952886270888929]
  - type: unicycle_first_order_0_sphere
    start: [111.70053316370223, 58.03375342978914, -1.2731641871346326]
    goal: [84.84668088485157, 98.81315340501676, -2.090780924850135]
  - type: unicycle_first_order_0_sphere
    start: [193.99951207344296, 5.003145981833072, 1.20236579533558]
    goal: [78.30505075062639, 176.2278957450069, -1.549980748076987]
  - type: unicycle_first_order_0_sphere
    start: [100.25458545874083, 206.3312645657656, -1.2600196940918458]
    goal: [156.3811540004698, 16.83603014184636, 2.477714170521627]
  - type: unicycle_first_order_0_sphere
    start: [69.35712942102859, 49.14331211588479, 2.695839246097285]
    goal: [201.25229332423848, 95.9259207144302, -0.65642398390322]
  - type: unicycle_first_order_0_sphere
    start: [188.05317160218806, 38.5096762432415, 0.5789789487344628]
    goal: [177.8846861812539, 32.82059595974783, 2.8513133856518014]
  - type: unicycle_first_order_0_sphere
    start: [147.5993501523819, 217.52716529195908, 2.661760776614172]
    goal: [188.6690633774983, 62.80913165885834, 1.0283305102248868]
  - type: unicycle_first_order_0_sphere
    start: [122.85471456060408, 168.72674454563045, 2.4733110467551995]
    goal: [59.39082621421175, 25.204190903774585, 1.769574128178549]
  - type: unicycle_first_order_0_sphere
    start: [55.169554256823055, 12.797813401845946, -0.14377896881009322]
    goal: [106.23537382489505, 35.11551063131595, 0.007199662381273342]
  - type: unicycle_first_order_0_sphere
    start: [41.61758302622709, 151.70448673460444, -2.095471208627491]
    goal: [5.814029967529205, 144.642315189492, -0.9344695066659443]
  - type: unicycle_first_order_0_sphere
    start: [54.05199683097743, 142.01571497272153, -1.0349059156225202]
    goal: [17.49373909662415, 209.7201792342678, -2.066935435977328]
  - type: unicycle_first_order_0_sphere
    start: [158.72753292093464, 220.76959526023577, -2.0740424866690996]
    goal: [89.15324936702345, 125.06113474298265, 2.983928125086062]
  - type: unicycle_first_order_0_sphere
    start: [214.181114361483, 49.74739555035736, 2.3286904589869932]
    goal: [219.21559446291295, 108.00527882609944, 0.9785878536871992]
  - type: unicycle_first_order_0_sphere
    start: [225.14756006829185, 69.20668735591754, -0.6835847667761339]
    goal: [179.51170327323075, 184.35345317679975, -2.560003281991242]
  - type: unicycle_first_order_0_sphere
    start: [172.55263017387935, 168.75265556117782, -2.4511424868276364]
    goal: [217.99119129239503, 109.59118879730939, -2.8367079875739964]
  - type: unicycle_first_order_0_sphere
    start: [96.08475757452148, 192.5508378206181, 0.07677810564830612]
    goal: [41.85481650003671, 44.80326295784547, -2.5947929125461604]
  - type: unicycle_first_order_0_sphere
    start: [89.88100963373769, 187.6976319221208, -3.058313171862282]
    goal: [151.1645835203971, 129.35251523877176, -2.9420056576510207]
  - type: unicycle_first_order_0_sphere
    start: [20.327448591493397, 107.35606296907343, -0.056495631186596285]
    goal: [138.64483740346475, 186.43982437278066, 2.818755335503849]
  - type: unicycle_first_order_0_sphere
    start: [201.68520573003238, 35.086265464242075, 1.9990133985156788]
    goal: [50.10564481514431, 104.78926285943177, -2.5339051152541687]
  - type: unicycle_first_order_0_sphere
    start: [114.10396544418496, 53.41225879331942, 0.3945813783084646]
    goal: [1.8930640083379413, 185.57875593415508, -2.1600319147788944]
  - type: unicycle_first_order_0_sphere
    start: [208.57147873742392, 112.92779601565347, -0.7154890670501581]
    goal: [117.62679129705998, 36.725395279332396, -1.0818582260606426]
  - type: unicycle_first_order_0_sphere
    start: [224.7032086111043, 16.516602518886216, -1.605758869606598]
    goal: [52.695277975171734, 194.54630015191628, 1.883497500218974]
  - type: unicycle_first_order_0_sphere
    start: [220.4531797217557, 230.4934055746711, -2.1264833179219367]
    goal: [15.512581405977436, 184.20290804514016, 0.847363764619347]
  - type: unicycle_first_order_0_sphere
    start: [62.080630625353585, 89.73555605319419, -0.2007648153915227]
    goal: [16.906781501784547, 219.3433040820913, 2.8829467298602642]
  - type: unicycle_first_order_0_sphere
    start: [48.90343026900697, 20.20158400643638, 2.594173221124559]
    goal: [30.37073422728095, 18.188037353578263, -2.2549158327682246]
  - type: unicycle_first_order_0_sphere
    start: [96.88378794599774, 49.422107766585825, -0.7464359045896285]
    goal: [20.180454841262033, 179.62766343373139, -1.3402144509033793]
  - type: unicycle_first_order_0_sphere
    start: [141.922097643241, 186.02610500895136, 1.0043146352235617]
    goal: [108.4154513954636, 59.59372400682306, -0.6980648933868712]
  - type: unicycle_first_order_0_sphere
    start: [229.32413407110738, 140.9977354454189, -2.3403390927791685]
    goal: [190.87338692784644, 72.21450357722567, 1.0950980445151934]
  - type: unicycle_first_order_0_sphere
    start: [159.43792247524812, 164.15900579544916, -2.990854970083785]
    goal: [132.2306549386822, 0.7169185615693284, 2.695613111246719]
  - type: unicycle_first_order_0_sphere
    start: [82.65666569702819, 45.3899472592696, 1.4378391892810098]
    goal: [78.81721475252343, 129.89644347591656, 2.6830534052439585]
  - type: unicycle_first_order_0_sphere
    start: [82.93971129530995, 186.62645549096788, 2.749801277917955]
    goal: [9.412676101334325, 156.0814572030358, -1.4614152525025124]
  - type: unicycle_first_order_0_sphere
    start: [5.959863453352498, 189.856210679195, -0.07022664007693402]
    goal: [126.2254801354299, 118.74711196274072, -0.005573484462478184]
  - type: unicycle_first_order_0_sphere
    start: [20.081334934787648, 58.206798972757475, -2.482156071543491]
    goal: [92.89967794219842, 186.00022940027637, -0.2466184551341497]
  - type: unicycle_first_order_0_sphere
    start: [72.03598735326995, 215.06500022087687, 2.9412213038237143]
    goal: [223.97025338232265, 227.33160493093814, -1.8681214874233938]
  - type: unicycle_first_order_0_sphere
    start: [94.65828840107716, 55.34258812956345, -2.422295806843013]
    goal: [99.43449340370924, 205.86736639570435, -0.6283859077014022]
  - type: unicycle_first_order_0_sphere
    start: [72.2246817832265, 106.34367890620395, 2.4263717878743716]
    goal: [194.56790017211748, 16.39665721963081, 0.18208549957609899]
  - type: unicycle_first_order_0_sphere
    start: [200.9833165721497, 128.7893124045787, -1.4258069909469002]
    goal: [119.97199100672248, 65.7319067342762, 2.9076391898625866]
  - type: unicycle_first_order_0_sphere
    start: [46.52631522686534, 46.91379948920574, -1.4397010963438581]
    goal: [60.488572345524474, 109.25908020066838, -1.8236069345139068]
  - type: unicycle_first_order_0_sphere
    start: [93.70756090155332, 65.13959987159313, -1.4068685020100737]
    goal: [96.14535014426758, 188.73032928485827, 0.19020829761163371]
  - type: unicycle_first_order_0_sphere
    start: [125.13515199688784, 58.37635516999279, -0.7192049002881973]
    goal: [170.29820556027488, 175.95083376405233, -0.18544318570383256]
  - type: unicycle_first_order_0_sphere
    start: [188.14442460006347, 59.87807553556643, -2.1597489488592863]
    goal: [157.78477179964852, 157.65230068273095, 1.7954280227354067]
  - type: unicycle_first_order_0_sphere
    start: [163.1159436322273, 129.37817539432703, 1.864680802298281]
    goal: [171.1100852030047, 20.350293558763187, -1.4201105519964656]
  - type: unicycle_first_order_0_sphere
    start: [78.28487380658069, 63.594747333491625, 2.9176300712968306]
    goal: [87.42141700688363, 194.34479688436747, -0.7654427811992082]
  - type: unicycle_first_order_0_sphere
    start: [66.80080277582155, 27.287048613839602, -2.8323492293205423]
    goal: [30.9435055631319, 99.74197658547305, 1.871763431140244]
  - type: unicycle_first_order_0_sphere
    start: [163.08905514049852, 139.52451445402767, -1.5305719134808167]
    goal: [201.570143427981, 9.195450376576234, 0.05069600142917974]
  - type: unicycle_first_order_0_sphere
    start: [132.05963759189757, 24.331517061534772, 1.2934462723104705]
    goal: [20.73296378449964, 11.719272111508744, 0.375574002687149]
  - type: unicycle_first_order_0_sphere
    start: [21.492361762949557, 124.51684236887773, -1.0848417424102275]
    goal: [59.03341470405298, 133.00060416312863, -0.13254456879513787]
  - type: unicycle_first_order_0_sphere
    start: [115.2037056584251, 114.06757943697733, -2.8064549809292316]
    goal: [225.621907394149, 85.54499504505554, -0.6877323602814815]
  - type: unicycle_first_order_0_sphere
    start: [49.46598635682511, 49.62632323672383, -1.4836035891396855]
    goal: [210.1116113399897, 92.89262605101764, 0.08609917907340092]
  - type: unicycle_first_order_0_sphere
    start: [202.96971378579826, 232.17567105197287, 0.29811149157794503]
    goal: [74.3690579265157, 169.4895827097143, -1.53020155470417]
  - type: unicycle_first_order_0_sphere
    start: [37.08527535257006, 230.00317656494653, 0.2893802777376875]
    goal: [117.61270556435562, 82.56819979035133, 1.4638136343641603]
  - type: unicycle_first_order_0_sphere
    start: [140.30013130568517, 141.30184684487583, 1.1245199494211633]
    goal: [82.84220256674287, 224.85978385273344, 3.0031926943672245]
  - type: unicycle_first_order_0_sphere
    start: [21.834779595620322, 122.5872554595179, 1.0776785830287414]
    goal: [2.1432210928623623, 56.937005131979234, 2.7878244493600466]
  - type: unicycle_first_order_0_sphere
    start: [176.26545458118952, 37.31409399693022, -2.678966967860498]
    goal: [34.90774821533861, 136.83579626735602, 0.2654794496378776]
  - type: unicycle_first_order_0_sphere
    start: [64.67785502679618, 154.65970580965538, -1.4410721685680854]
    goal: [157.0942000582651, 22.54726672899409, 1.246481823928332]
  - type: unicycle_first_order_0_sphere
    start: [55.15142952405646, 88.34971417966993, 1.5051913869113056]
    goal: [220.08566781885568, 175.93544534166216, 2.113851258110606]
  - type: unicycle_first_order_0_sphere
    start: [72.77424284956483, 44.40877705786464, 0.44974887023363275]
    goal: [52.62645081895134, 144.15844497189929, 0.5133350369764789]
  - type: unicycle_first_order_0_sphere
    start: [38.26350267534413, 79.87081726956932, -0.7200146618730323]
    goal: [58.85207584342202, 142.95096647867217, 1.5869005870383281]
  - type: unicycle_first_order_0_sphere
    start: [206.90371283588485, 78.58266217303262, 2.2422154192125427]
    goal: [196.20887349399183, 81.90027027501365, 2.243225071874109]
  - type: unicycle_first_order_0_sphere
    start: [139.46047991280383, 146.14536169253049, 2.7279408473076447]
    goal: [74.70980386127026, 201.60312935023592, -1.0049675338598796]
  - type: unicycle_first_order_0_sphere
    start: [165.5553692941004, 146.9573310424977, -1.0061571103377203]
    goal: [29.753645479606206, 165.05442533102698, -0.9129160327287495]
  - type: unicycle_first_order_0_sphere
    start: [124.55505912611429, 182.7896333649119, 1.131363869916763]
    goal: [171.22852084665757, 155.05450551528563, -1.2925011563326338]
  - type: unicycle_first_order_0_sphere
    start: [119.79053659164258, 59.88509122915715, -3.13572572049246]
    goal: [231.18060955671794, 217.3234171568685, -0.3037182067745805]
  - type: unicycle_first_order_0_sphere
    start: [23.348303559944647, 63.67872056694171, -2.9810130262055226]
    goal: [24.588504696288172, 11.020697969694702, 1.0835233097689052]
  - type: unicycle_first_order_0_sphere
    start: [156.2738517227319, 42.38763744546074, -2.064609925977591]
    goal: [96.31078770990023, 225.06625546033686, 1.3615123931168371]
  - type: unicycle_first_order_0_sphere
    start: [43.201675554982415, 98.51268535709762, 1.1483360303663828]
    goal: [75.68725727856724, 130.79678466831933, 1.0570954637769239]
  - type: unicycle_first_order_0_sphere
    start: [104.98237485136383, 225.67105451127304, 1.5812188639507436]
    goal: [88.70698560063786, 47.036749545684344, -2.536207476625194]
  - type: unicycle_first_order_0_sphere
    start: [7.813648554818683, 173.69622346715755, 2.39242268477067]
    goal: [226.73262435435544, 116.67693107590183, -2.5799775442417863]
  - type: unicycle_first_order_0_sphere
    start: [188.26128833270846, 94.44624793595122, -2.467020062402455]
    goal: [17.638799001676645, 83.60979490395584, 2.6694597977060086]
  - type: unicycle_first_order_0_sphere
    start: [60.056173938334275, 162.74576077583117, -1.1144791329187944]
    goal: [96.01845835702247, 57.63571472070498, -1.1609567473333042]
  - type: unicycle_first_order_0_sphere
    start: [211.9420307352033, 158.90549655349128, 1.300225527902711]
    goal: [141.50523085194308, 42.30634814371781, -0.6666910225434766]
  - type: unicycle_first_order_0_sphere
    start: [231.03002378360046, 100.33346887104149, 0.7122997182486204]
    goal: [151.41835763402938, 71.35331844950396, -0.9682687908417007]
  - type: unicycle_first_order_0_sphere
    start: [0.8771115761914952, 24.160476691587473, 3.058963900599002]
    goal: [215.56472318775425, 169.0372071539864, -0.18103078359490166]
  - type: unicycle_first_order_0_sphere
    start: [138.80715186525808, 139.54114367598288, 1.890248118387345]
    goal: [33.43692968260164, 35.4404905858016, -2.263321984017324]
  - type: unicycle_first_order_0_sphere
    start: [34.667391786279424, 13.239845799340774, -0.7306359042515727]
    goal: [67.22357147222377, 192.59883479238997, -3.1286809462560634]
  - type: unicycle_first_order_0_sphere
    start: [200.87840577478406, 180.93146665540297, 0.944315473229552]
    goal: [47.250752485141895, 97.52901110507416, -2.5058498118952124]
  - type: unicycle_first_order_0_sphere
    start: [24.3019392284925, 105.21011920793023, -0.08916057914346665]
    goal: [138.28902368032212, 97.32745360220225, 2.3885784210862813]
  - type: unicycle_first_order_0_sphere
    start: [42.099512398802794, 92.38158641325147, -1.934821556063045]
    goal: [230.88001842644837, 26.75874932634344, 2.410691985315162]
  - type: unicycle_first_order_0_sphere
    start: [157.1127512457245, 232.5732020887879, 1.364781877433611]
    goal: [185.2819213572595, 43.483996147318884, -0.5251990905781385]
  - type: unicycle_first_order_0_sphere
    start: [62.614192173853475, 120.90855960104004, 2.3983888313118626]
    goal: [195.1455575926405, 55.56876732550155, 1.788918995791117]
  - type: unicycle_first_order_0_sphere
    start: [81.47524341921782, 50.50777741583068, -1.8967264550983358]
    goal: [114.40356767779743, 152.09687091517932, -0.2726179127816484]
  - type: unicycle_first_order_0_sphere
    start: [24.28184004456037, 115.10842348116263, -2.9099701034046634]
    goal: [34.95645717386998, 43.5092774689506, 1.9983644378914676]
  - type: unicycle_first_order_0_sphere
    start: [200.1155707179101, 229.0708335194083, -2.9227489083550835]
    goal: [91.75153272449705, 226.2223327667436, -2.0467834797906477]
  - type: unicycle_first_order_0_sphere
    start: [229.67732600430855, 135.35478782162377, 0.47047120438991374]
    goal: [191.1209470454841, 39.70310902663765, -0.8260889780479306]
  - type: unicycle_first_order_0_sphere
    start: [174.4906341321817, 13.11476865177805, 0.3753309515359411]
    goal: [41.0713163159043, 188.50571933257848, -1.657018577505669]
  - type: unicycle_first_order_0_sphere
    start: [131.37823309640967, 78.1662424445244, 2.997803082466949]
    goal: [207.56880738199928, 10.736344119347832, 3.1370675687155085]
  - type: unicycle_first_order_0_sphere
    start: [232.42631346951867, 95.06400650295478, -1.9575265014092007]
    goal: [9.170984590835872, 93.47428531909573, 0.8792355503350926]
  - type: unicycle_first_order_0_sphere
    start: [228.3055273412971, 20.541338706500152, 2.6530082613283383]
    goal: [104.38065617897814, 163.8690277728844, 1.4567480301730962]
  - type: unicycle_first_order_0_sphere
    start: [196.91164310863516, 33.35524994589179, 0.43476909241949757]
    goal: [67.24761279471645, 121.27217309268036, 2.3495771557229395]
  - type: unicycle_first_order_0_sphere
    start: [107.53382490165838, 40.24757440236934, 0.06693025780493933]
    goal: [113.29329442760547, 28.056893304970313, 0.7732092402260826]
  - type: unicycle_first_order_0_sphere
    start: [30.956252878490005, 44.83571766702416, -0.09218433763815215]
    goal: [121.86419159797023, 64.5990282988186, 0.5208012133448863]
  - type: unicycle_first_order_0_sphere
    start: [134.99988775926073, 24.970723348639357, -2.552821379292873]
    goal: [220.72610307157964, 210.60282332602398, 0.4769177593156666]
  - type: unicycle_first_order_0_sphere
    start: [85.09566891301554, 61.533926707623834, 1.0315390882668707]
    goal: [35.507507458420655, 156.4378589046034, 2.6894343658233417]
  - type: unicycle_first_order_0_sphere
    start: [60.82304205208152, 228.6167543644565, 2.1269087395407453]
    goal: [146.19446392234624, 125.0678926560703, -0.3010955883862332]
  - type: unicycle_first_order_0_sphere
    start: [150.2407926734699, 43.44040742256055, 1.2417206700604089]
    goal: [54.42990048838863, 65.91903258879192, 2.602956630364737]
  - type: unicycle_first_order_0_sphere
    start: [87.46144180065795, 39.62710228606676, 0.24581691064482092]
    goal: [44.144692047900165, 189.8996476416938, -0.17929918849083082]
  - type: unicycle_first_order_0_sphere
    start: [165.31609634469072, 206.65994978831566, 2.1863306506535185]
    goal: [44.61122975602362, 131.26968693162462, -0.6837538400521788]
  - type: unicycle_first_order_0_sphere
    start: [5.621846075581097, 49.21580069853358, -1.9471853805207788]
    goal: [64.34959509053918, 5.144009565449215, -0.3397375976245187]
  - type: unicycle_first_order_0_sphere
    start: [20.73288700849336, 110.68232893896182, -0.6706123927433039]
    goal: [21.778211124342977, 184.19411499165906, 2.9179411598890983]
  - type: unicycle_first_order_0_sphere
    start: [231.02706284365314, 110.33652343520562, 2.1608033670112885]
    goal: [94.37909304055835, 159.61719314068813, -1.9861541248772914]
  - type: unicycle_first_order_0_sphere
    start: [184.87845149745272, 95.09793689284763, -0.8182745879145465]
    goal: [214.9326274905077, 49.94246275892278, 0.15511386335421884]
  - type: unicycle_first_order_0_sphere
    start: [79.07518857946, 187.85398360274462, -2.458838098696844]
    goal: [145.21661408592743, 205.67191941324273, -1.3395564342508945]
  - type: unicycle_first_order_0_sphere
    start: [210.6755270497157, 40.5737684038, 1.5360055290102954]
    goal: [182.10695019665462, 213.90377373077965, -2.2362228721516475]
  - type: unicycle_first_order_0_sphere
    start: [47.694551458359186, 125.49869469472802, 0.15623484107968677]
    goal: [135.09247016328246, 154.05938092028032, 0.9411424363142098]
  - type: unicycle_first_order_0_sphere
    start: [197.63957342992123, 224.3451803517673, -1.4586284790291246]
    goal: [178.8784049033695, 180.61954513362252, 0.01856661962538908]
  - type: unicycle_first_order_0_sphere
    start: [187.7585550117565, 64.27113845565525, 0.6586970762091706]
    goal: [37.33489570947907, 114.88807155293028, -2.0964983916753477]
  - type: unicycle_first_order_0_sphere
    start: [108.03365263828655, 152.60074632728413, -1.018585602870139]
    goal: [177.80536548353416, 155.63698257200875, 3.0329663058952194]
  - type: unicycle_first_order_0_sphere
    start: [114.81975908217562, 178.79710737603156, -2.7580993820070234]
    goal: [63.382548915886105, 5.822340233900201, 2.010971096013904]
  - type: unicycle_first_order_0_sphere
    start: [7.40669601564187, 166.08090183896863, 1.9204956353800728]
    goal: [133.0043600096193, 50.09694907988631, 2.1931686893771962]
  - type: unicycle_first_order_0_sphere
    start: [124.26159242070607, 220.06980946740066, -0.5666871622863678]
    goal: [192.6929979369892, 61.72386799391144, 2.150378778155626]
  - type: unicycle_first_order_0_sphere
    start: [68.72260648332293, 149.61508929474203, -1.3772550526972935]
    goal: [140.52720352752723, 181.2555117082656, -2.111503560146907]
  - type: unicycle_first_order_0_sphere
    start: [179.68780544849568, 92.92232508485314, -1.0910143435540096]
    goal: [32.828100347008, 94.45572953526562, -3.088731663659174]
  - type: unicycle_first_order_0_sphere
    start: [10.058032782934642, 44.25941723837116, 2.565609614802434]
    goal: [116.07963733447474, 219.84872406898336, -0.05548366390760284]
  - type: unicycle_first_order_0_sphere
    start: [184.84976110863374, 8.394654567356588, -2.9885677866824776]
    goal: [129.4645665519088, 76.05936193476244, -0.6480597762550406]
  - type: unicycle_first_order_0_sphere
    start: [2.1600863467311866, 135.89620439777394, 2.800588285855987]
    goal: [5.596069827610476, 49.2523117087907, -1.6091038845395194]
  - type: unicycle_first_order_0_sphere
    start: [39.10979835888992, 23.01371943533716, -0.5108435201571448]
    goal: [212.64027445997448, 34.22639897445146, 2.0893505586131083]
  - type: unicycle_first_order_0_sphere
    start: [110.63261843116332, 217.07549220922849, 2.912708257829701]
    goal: [33.59945914378505, 4.59449350198971, -1.7896176102105263]
  - type: unicycle_first_order_0_sphere
    start: [89.31510536363055, 101.5163662618248, -0.28546665788272163]
    goal: [218.06175882924072, 19.959613002833315, -3.0167110836088686]
  - type: unicycle_first_order_0_sphere
    start: [30.007353359501202, 78.3079639191328, -1.893348294363947]
    goal: [10.396002837193771, 121.23529320992242, -2.952609094778304]
  - type: unicycle_first_order_0_sphere
    start: [122.17002009767565, 171.58521865404924, -1.6313026973279148]
    goal: [22.325092296566126, 231.16522954413574, -0.7180292919987785]
  - type: unicycle_first_order_0_sphere
    start: [168.7205890484717, 68.36031260595861, 1.5335919088361347]
    goal: [21.684462589270773, 137.71207661883716, -2.715025730858679]
  - type: unicycle_first_order_0_sphere
    start: [222.9769082547805, 52.940513626575495, -1.7755261942707026]
    goal: [174.83913713287026, 161.22597794971435, 1.0342228065679304]
  - type: unicycle_first_order_0_sphere
    start: [167.7329108310041, 183.56348451428522, 1.4049400224987272]
    goal: [208.6458449278166, 206.78613335938053, -2.273064809559732]
  - type: unicycle_first_order_0_sphere
    start: [198.81784000500812, 163.2265297442883, -1.457579347636227]
    goal: [53.09462253642899, 89.52674178659602, 1.372983251852184]
  - type: unicycle_first_order_0_sphere
    start: [69.7199173183421, 117.76652427782275, 0.32139003031609414]
    goal: [38.225666238953316, 84.05304847653066, -2.0049185780014973]
  - type: unicycle_first_order_0_sphere
    start: [143.46136846333428, 62.03692087828701, -2.528914452936326]
    goal: [164.4278822458293, 33.229128776534324, 1.2401017475248954]
  - type: unicycle_first_order_0_sphere
    start: [195.1939572428698, 119.52905618799029, 0.4185942732619199]
    goal: [115.31328460883854, 97.26874375388304, 0.20090793412050045]
  - type: unicycle_first_order_0_sphere
    start: [11.448698389428602, 134.4580231705787, 2.8303191655462356]
    goal: [160.04658822202896, 51.833622165816784, 0.1438015371005963]
  - type: unicycle_first_order_0_sphere
    start: [130.27500460525832, 176.2843828057208, 2.3970480812918824]
    goal: [95.94793752481635, 4.714011442945112, -1.786764678477333]
  - type: unicycle_first_order_0_sphere
    start: [140.19264303551904, 207.9795392142807, 0.8491802938968114]
    goal: [218.40277313702086, 173.47028124686935, 0.9062605039914704]
  - type: unicycle_first_order_0_sphere
    start: [74.72324346913022, 56.15773059245004, -2.2167422090814597]
    goal: [23.702750498496602, 2.18516096547856, -3.011787877949085]
  - type: unicycle_first_order_0_sphere
    start: [197.61398207905253, 112.92589937354134, -1.7677637503027834]
    goal: [129.79852380770836, 205.41855797763156, -2.7639675820759964]
  - type: unicycle_first_order_0_sphere
    start: [161.49507290308514, 158.49123999927394, -0.6173973618572344]
    goal: [199.30123998683646, 100.32720523108637, 1.3819744642952685]
  - type: unicycle_first_order_0_sphere
    start: [10.509757501045106, 217.4990268093088, -1.6629448503531479]
    goal: [180.91178559995058, 223.96728514004585, -1.143264231029837]
  - type: unicycle_first_order_0_sphere
    start: [10.150213460917312, 129.42336786782332, 0.9879716812692569]
    goal: [223.5966714420685, 169.3124116042667, -2.8831531670280306]
  - type: unicycle_first_order_0_sphere
    start: [73.47717072216967, 8.796857524528905, -1.6031615552649865]
    goal: [32.97735895536027, 84.67990902543438, -1.2319947711513215]
  - type: unicycle_first_order_0_sphere
    start: [31.36000091912777, 160.41502000806526, 3.0143411113934295]
    goal: [144.4561457507107, 103.46036758185919, -1.29254364013433]
  - type: unicycle_first_order_0_sphere
    start: [52.18198825065727, 211.89507562509417, -0.684747261548821]
    goal: [20.894270694535955, 118.74118228389801, -2.620992014267139]
  - type: unicycle_first_order_0_sphere
    start: [207.10583632947987, 7.866994296587332, -2.9409194440116244]
    goal: [79.82796859649329, 107.83613148204338, 1.19755079442458]
  - type: unicycle_first_order_0_sphere
    start: [174.2305740483318, 122.38397448203335, -0.2687893837036839]
    goal: [94.58232395202916, 86.24747513733368, 1.937672528497635]
  - type: unicycle_first_order_0_sphere
    start: [143.63218760092485, 120.42256463119446, -3.0007038345562598]
    goal: [172.00607514643903, 201.0202878158454, 2.253935820649513]
  - type: unicycle_first_order_0_sphere
    start: [6.186478386450065, 115.73557500219589, -2.9919463047534034]
    goal: [219.85685801766064, 77.29883583031499, -2.958517268534582]
  - type: unicycle_first_order_0_sphere
    start: [112.20178563927095, 140.16866142348354, -0.878287235035121]
    goal: [215.47333068634833, 141.48186601846422, -1.7437258454413436]
  - type: unicycle_first_order_0_sphere
    start: [114.8974043362915, 5.827629367468234, 1.8214701448866162]
    goal: [200.25976008991847, 74.87365665258025, 0.2373271757169264]
  - type: unicycle_first_order_0_sphere
    start: [166.34004502190604, 65.73476028841573, 3.0830061568057996]
    goal: [53.97151099690917, 102.88077981595552, -2.0623494289596174]
  - type: unicycle_first_order_0_sphere
    start: [62.28432065523141, 165.9179053323938, 0.578139546016426]
    goal: [22.21120264443619, 129.97848131167416, 2.298101604651422]
  - type: unicycle_first_order_0_sphere
    start: [105.05979639720923, 106.80771608775714, -0.25744356177535277]
    goal: [172.03195716745776, 140.1268623417303, 1.323068420171957]
  - type: unicycle_first_order_0_sphere
    start: [218.6294449424325, 18.789291211714687, -1.767597001291392]
    goal: [20.955056975278133, 10.38630010401892, -3.1117735065886722]
  - type: unicycle_first_order_0_sphere
    start: [128.20998473848235, 12.942541540006943, -1.1789608910882903]
    goal: [38.84080511245885, 38.452454056792384, 0.5774641134616365]
  - type: unicycle_first_order_0_sphere
    start: [149.24345663521584, 118.50535063213351, 2.585910498883771]
    goal: [49.02769333262246, 62.868158810414656, -1.4979393451975522]
  - type: unicycle_first_order_0_sphere
    start: [73.0631171836365, 12.24440627129833, 2.2434606046559047]
    goal: [82.16152549130138, 188.69095596888016, 2.002409199434556]
  - type: unicycle_first_order_0_sphere
    start: [169.70762877640234, 130.28606014793758, 2.7741960983871286]
    goal: [189.70550278106418, 113.85750973652019, -0.4039124297594081]
  - type: unicycle_first_order_0_sphere
    start: [93.36872840455554, 73.10393815663558, -2.9896131213894694]
    goal: [179.24752531026, 42.52095584518894, -0.12380497143578051]
  - type: unicycle_first_order_0_sphere
    start: [178.13456813809893, 99.75936578494328, 2.427994446351141]
    goal: [11.864931346726992, 187.54319180291023, 2.1492299220348627]
  - type: unicycle_first_order_0_sphere
    start: [199.40046489731125, 104.4010530331601, 2.7012850202682737]
    goal: [104.8309435084888, 17.625437665211575, -2.274729728758695]
  - type: unicycle_first_order_0_sphere
    start: [55.47683387867862, 69.90413075736241, -2.5216066847881837]
    goal: [61.548398101322476, 174.38041992369253, -2.91662055654798]
  - type: unicycle_first_order_0_sphere
    start: [179.34219906977853, 174.30155640601066, -0.3768656237675687]
    goal: [180.6401249756865, 184.28651927154704, -1.060687580708692]
  - type: unicycle_first_order_0_sphere
    start: [223.60524322573795, 174.4546015975678, 2.8243298450014773]
    goal: [101.72452441031506, 102.05365559544124, 2.5306615145676705]
  - type: unicycle_first_order_0_sphere
    start: [211.5113988599643, 166.23878492201277, 2.305788446458572]
    goal: [85.96303410693068, 137.56941636077792, -0.3547182134084039]
  - type: unicycle_first_order_0_sphere
    start: [110.58382784596449, 22.971269681785582, 0.7414788333862479]
    goal: [189.68741780280774, 34.54940230639685, -1.4002024410765344]
  - type: unicycle_first_order_0_sphere
    start: [146.2696371530381, 199.56902259121355, 3.0469607888993044]
    goal: [93.9469476141291, 162.53494598978259, -3.0671835271796315]
  - type: unicycle_first_order_0_sphere
    start: [63.08043924291912, 154.03984424279358, 2.0710028810478924]
    goal: [100.59911031797837, 22.744160980864986, -3.0832963156656508]
  - type: unicycle_first_order_0_sphere
    start: [147.2166270251023, 185.14314206490215, -2.4820678208090814]
    goal: [47.4452139621021, 130.65179862853142, 2.556531207289317]
  - type: unicycle_first_order_0_sphere
    start: [207.48371079645287, 200.34379268079482, -3.0451481054835963]
    goal: [180.37700247619867, 20.020502232611047, 2.2573939662578626]
  - type: unicycle_first_order_0_sphere
    start: [75.58673008314885, 19.529789923045108, 1.2591951195138975]
    goal: [27.86746544285519, 191.2922256869478, -1.0883248989761345]
  - type: unicycle_first_order_0_sphere
    start: [67.64717812047031, 126.73054491813846, 1.6370033820924368]
    goal: [139.15622172829038, 71.13889472228192, -2.5299198001572396]
  - type: unicycle_first_order_0_sphere
    start: [138.06353469215557, 119.47874893798195, 3.0541675366362924]
    goal: [134.27512176961486, 31.74345838353759, 1.5433676897897302]
  - type: unicycle_first_order_0_sphere
    start: [39.77562793332397, 83.70455900104729, 1.1091426581361814]
    goal: [143.96254527965164, 35.09729115086665, 0.8362044903156733]
  - type: unicycle_first_order_0_sphere
    start: [5.4122870857711325, 180.14884902327597, -0.5423921853315714]
    goal: [218.5803146775581, 27.19582422391341, 2.146656263306866]
  - type: unicycle_first_order_0_sphere
    start: [196.72354596408536, 231.42330596808821, 2.583539980042393]
    goal: [222.08563422291746, 139.17614759345886, -0.37887164185575806]
  - type: unicycle_first_order_0_sphere
    start: [165.56738340017793, 127.22871723671511, -2.9710765852581784]
    goal: [9.453828384898095, 223.65517561586003, 0.5133069082692736]
  - type: unicycle_first_order_0_sphere
    start: [158.5815162932132, 34.194660624839194, -0.39430381036425866]
    goal: [87.87140511943606, 84.9817262865959, 2.7379382759593955]
  - type: unicycle_first_order_0_sphere
    start: [87.77108315328385, 16.099141354048875, 1.2761156366453976]
    goal: [100.4303925951997, 3.471817383437471, 2.632929482816322]
  - type: unicycle_first_order_0_sphere
    start: [110.85449890114181, 111.9454762305122, -2.0958216658767714]
    goal: [221.8460985018619, 231.89094780197462, -1.900407722641058]
  - type: unicycle_first_order_0_sphere
    start: [71.36455500780241, 159.05150452621604, -0.21614207152262077]
    goal: [39.9677061461405, 107.66196026690189, 1.6584196160685272]
  - type: unicycle_first_order_0_sphere
    start: [31.703928661099987, 119.80239953639975, 2.838039212953208]
    goal: [227.94185060490346, 153.50625631615267, -0.5631814255661145]
  - type: unicycle_first_order_0_sphere
    start: [171.45601077998543, 44.62705896007917, -1.051628749673149]
    goal: [16.59716729835162, 185.76980050982718, -1.9734197671262745]
  - type: unicycle_first_order_0_sphere
    start: [10.109668243110995, 167.7951855512954, 2.8393229903396433]
    goal: [181.94509284264683, 34.30191196184196, 1.9442464657517435]
  - type: unicycle_first_order_0_sphere
    start: [113.24417310492622, 231.88368905199187, -1.0046179769135533]
    goal: [41.12475221898431, 55.26799246723915, 1.8474787823611551]
  - type: unicycle_first_order_0_sphere
    start: [4.759240711871017, 39.70098876006391, -1.27058434078108]
    goal: [155.5229354293963, 50.582378898271955, -3.0115272313756316]
  - type: unicycle_first_order_0_sphere
    start: [79.24815688838423, 123.92655118373972, 0.4354020201869151]
    goal: [116.00018963431619, 213.61033295452896, 2.974902433742244]
  - type: unicycle_first_order_0_sphere
    start: [167.71355298527257, 94.35396994014177, 0.7734045316446307]
    goal: [96.01672912786191, 47.84757258789375, -0.6127247402605711]
  - type: unicycle_first_order_0_sphere
    start: [27.86548471748401, 9.51863669259264, 2.9169814380858003]
    goal: [213.0976825461721, 111.39742634614501, -1.6393574943286229]
  - type: unicycle_first_order_0_sphere
    start: [206.5292479355882, 105.2885455742994, -1.221450232369266]
    goal: [73.22575264269027, 115.56492563128128, 2.1261658307979543]
  - type: unicycle_first_order_0_sphere
    start: [103.40542970388731, 112.80547534708896, 0.4046618460825395]
    goal: [79.00888951443827, 218.87120142047706, 2.141686711178754]
  - type: unicycle_first_order_0_sphere
    start: [76.60378456680034, 220.9832201731761, 1.360452411684265]
    goal: [22.814132542887275, 159.9282874714038, 0.6447907533973121]
  - type: unicycle_first_order_0_sphere
    start: [187.00256748575845, 91.51159916604449, 0.04394681321876304]
    goal: [199.20010604808803, 14.513177687913277, 2.877963382775703]
  - type: unicycle_first_order_0_sphere
    start: [14.611714098576448, 229.86563844608415, -0.4243679381761325]
    goal: [115.98456474222107, 40.73568374312796, 1.3535267307157612]
  - type: unicycle_first_order_0_sphere
    start: [13.727025858979145, 53.81665440470069, 2.942358494462952]
    goal: [114.09770818598756, 73.46173844894732, -2.2256558141597957]
  - type: unicycle_first_order_0_sphere
    start: [81.51013414567478, 185.30064639091654, -2.8883663515132563]
    goal: [21.624771519961577, 3.6740239463194793, -2.6800601171324083]
  - type: unicycle_first_order_0_sphere
    start: [130.94195409288608, 112.40435321320278, -0.28200486811728886]
    goal: [64.6971132079763, 16.465508924746274, 0.6656614459853354]
  - type: unicycle_first_order_0_sphere
    start: [18.39084573420152, 15.332249243166077, -1.480512829818354]
    goal: [195.49959827693246, 78.45393736651829, 2.0679929458296753]
  - type: unicycle_first_order_0_sphere
    start: [32.54690735973292, 191.70005637484462, -2.1496238438192066]
    goal: [4.0403545886222245, 153.12566242834586, -1.8132048600482529]
  - type: unicycle_first_order_0_sphere
    start: [80.75651680422182, 27.11193973863421, 1.81152740728602]
    goal: [146.29908414004305, 137.73981451588725, -1.417898419825843]
  - type: unicycle_first_order_0_sphere
    start: [221.88387553672496, 44.73225869617888, -1.9461331270271085]
    goal: [145.52937816302207, 86.17504729240424, 1.3326592931704777]
  - type: unicycle_first_order_0_sphere
    start: [11.136595201823866, 223.97063211726584, 0.46922004704887943]
    goal: [102.83225057641057, 120.87271808913002, -3.118260515865925]
  - type: unicycle_first_order_0_sphere
    start: [133.2072590042097, 108.81676511740814, -2.524299241965892]
    goal: [231.18683934419334, 202.56838160263828, -1.428662449350974]
  - type: unicycle_first_order_0_sphere
    start: [129.9835009968266, 223.8785821506262, 0.7909320548301264]
    goal: [80.16379533091529, 118.0259678881862, 0.16688541069227814]
  - type: unicycle_first_order_0_sphere
    start: [191.98881803110388, 43.89950298353325, 2.160363838078565]
    goal: [22.34415935661025, 119.19009989258213, -0.7591704065139675]
  - type: unicycle_first_order_0_sphere
    start: [121.78371593036645, 215.82556106819274, -0.06521635330144404]
    goal: [197.39904876874326, 20.100310764980932, 0.1543585873615636]
  - type: unicycle_first_order_0_sphere
    start: [53.08126671536043, 199.94856528615438, 2.837281602371567]
    goal: [213.7162274484211, 99.75541667262135, 2.32039980837908]
  - type: unicycle_first_order_0_sphere
    start: [65.29946531526494, 208.17563891973714, 1.0804602923343438]
    goal: [183.05368099975252, 212.27399349378186, 0.948626650195731]
  - type: unicycle_first_order_0_sphere
    start: [73.34257883718392, 100.26793906752381, -0.1295177882647658]
    goal: [86.95928436917114, 35.50957562829137, -2.3601504314237083]
  - type: unicycle_first_order_0_sphere
    start: [5.1043602185719665, 172.46036701632792, -0.2890505234556757]
    goal: [175.20883215154177, 174.79940251698383, -1.3059523161296982]
  - type: unicycle_first_order_0_sphere
    start: [171.4359495746666, 63.2182238872402, -0.9345209330525317]
    goal: [205.12639891382656, 127.00403196382385, 2.5257278946679396]
  - type: unicycle_first_order_0_sphere
    start: [198.97191961063217, 171.7160092938789, -0.7371473611092889]
    goal: [68.2856597842072, 131.61450651457773, -0.6306466651342775]
  - type: unicycle_first_order_0_sphere
    start: [203.40176579194602, 229.01816198502965, -0.8175468125030623]
    goal: [106.09163884547964, 33.023393110289796, -2.3027943385167347]
  - type: unicycle_first_order_0_sphere
    start: [3.4983956750927887, 151.91300694911791, 2.0376177472589108]
    goal: [60.02777358056754, 232.0621187567148, -0.8383293011801407]
  - type: unicycle_first_order_0_sphere
    start: [195.7460904000216, 171.5535358652114, 0.0900675129930808]
    goal: [102.14126237189974, 175.45643728017836, 0.8351184970363361]
  - type: unicycle_first_order_0_sphere
    start: [71.17963149530058, 195.98781461439128, -1.1834315928633283]
    goal: [179.21882715444204, 210.20855080487016, 1.4359935737427056]
  - type: unicycle_first_order_0_sphere
    start: [215.66401525356352, 61.00779356342719, -0.07040444829197323]
    goal: [147.2343885184672, 120.30737456069197, -2.8983110415162754]
  - type: unicycle_first_order_0_sphere
    start: [201.94978368530366, 3.7690776545063254, -0.9516918897125644]
    goal: [163.80136050807022, 99.20645541012058, -2.608571409750378]
  - type: unicycle_first_order_0_sphere
    start: [144.84725698450794, 81.94782340538534, 2.131823168430688]
    goal: [31.698735290627027, 77.83912207826565, -0.35079226292953924]
  - type: unicycle_first_order_0_sphere
    start: [183.39013666540708, 187.14760638373676, 0.3100004606352065]
    goal: [163.4582708315695, 185.33228883646615, -0.9145841956350322]
  - type: unicycle_first_order_0_sphere
    start: [189.25942468267775, 7.797789674196335, 0.057453981193742454]
    goal: [204.7070332081641, 55.917304566092575, -1.0648119221773782]
  - type: unicycle_first_order_0_sphere
    start: [96.1787842004262, 219.16421291686794, 2.288198279622435]
    goal: [24.49687647779533, 223.91044524832202, -0.14211738669619223]
  - type: unicycle_first_order_0_sphere
    start: [132.3469761906348, 169.06342799018418, -3.0891012909884603]
    goal: [98.43437114231922, 16.83274996780842, 2.1643797946533]
  - type: unicycle_first_order_0_sphere
    start: [226.46655348005248, 217.10574160872744, -2.988752554071119]
    goal: [149.78948560205995, 81.80651092333655, 2.8846122619161703]
  - type: unicycle_first_order_0_sphere
    start: [70.69179339886011, 100.56300543959313, -1.1122580589741098]
    goal: [193.20263329875297, 211.87562335808212, 1.0484835289481333]
  - type: unicycle_first_order_0_sphere
    start: [107.59058811353543, 146.2231738830179, 1.2999882818936914]
    goal: [37.04676728461893, 5.242276114371947, 0.21764653724174288]
  - type: unicycle_first_order_0_sphere
    start: [161.76597870414471, 84.11094465846189, -2.938582270477215]
    goal: [5.704316284634967, 99.43858305944687, -0.4957739447292506]
  - type: unicycle_first_order_0_sphere
    start: [5.946924542506166, 19.766027123190014, 0.5539644386738605]
    goal: [221.79423808572736, 168.0972267374739, 2.1950148640190585]
  - type: unicycle_first_order_0_sphere
    start: [154.35386913022202, 187.56523860437983, 0.8284978756641674]
    goal: [185.4311584261164, 198.75885171784276, -2.468167045637104]
  - type: unicycle_first_order_0_sphere
    start: [171.56184240061447, 168.58674171643614, -1.2496662986713347]
    goal: [84.25953843747203, 88.62432921450821, 0.4281755890739296]
  - type: unicycle_first_order_0_sphere
    start: [133.5690964310388, 31.365608858089, 1.8921182794582734]
    goal: [143.0196781588551, 213.50884821781685, 0.35119412075198797]
  - type: unicycle_first_order_0_sphere
    start: [9.775025621336944, 214.840971662808, -2.084919620572978]
    goal: [227.63740879300008, 61.12991110732507, -1.554005141390898]
  - type: unicycle_first_order_0_sphere
    start: [47.29232469996885, 162.11966905284729, -2.258507610921779]
    goal: [18.94933198220512, 185.00660459126615, 2.2738560187326575]
  - type: unicycle_first_order_0_sphere
    start: [218.17549350995483, 134.16962925088998, -1.172817628499734]
    goal: [162.22010314557488, 140.2160026901219, -1.785193904432441]
  - type: unicycle_first_order_0_sphere
    start: [216.48257250465437, 90.76210451186168, -2.603246131753915]
    goal: [94.99948818690788, 208.44380733548581, 0.15659460897781186]
  - type: unicycle_first_order_0_sphere
    start: [105.19531361124639, 48.92552625958471, 2.70195541876683]
    goal: [102.3411071738179, 204.39170000016887, 1.447423892151555]
  - type: unicycle_first_order_0_sphere
    start: [25.334867381098327, 88.67757413609836, 2.298250200594646]
    goal: [59.57758866391929, 47.61641322668451, 0.2741294894028292]
  - type: unicycle_first_order_0_sphere
    start: [64.23298969200674, 60.38100684895263, 2.2167763182947136]
    goal: [38.22176204737764, 153.86050127860864, 1.1981966259576904]
  - type: unicycle_first_order_0_sphere
    start: [198.0341779563772, 9.025330907474878, 2.764684625363616]
    goal: [20.871720591279676, 218.47917337543257, -2.5929674325714376]
  - type: unicycle_first_order_0_sphere
    start: [100.74533245548645, 13.947263275511611, -2.738155261358868]
    goal: [142.45692300231514, 209.56732691528762, 2.662857493352952]
  - type: unicycle_first_order_0_sphere
    start: [197.20763742787406, 83.73524354253001, -2.194762127414588]
    goal: [72.58864118969849, 24.794342780892993, -2.844435357894787]
  - type: unicycle_first_order_0_sphere
    start: [4.699000214523967, 144.14903195391634, -1.0406212080106139]
    goal: [154.74712593161064, 191.65365679011416, -1.028567536763516]
  - type: unicycle_first_order_0_sphere
    start: [55.35278217192547, 214.97249537526184, -2.3451594530316555]
    goal: [217.7522743110077, 206.10924718298372, -2.3783212414663293]
  - type: unicycle_first_order_0_sphere
    start: [59.38940912564251, 28.62076045180862, -1.7924282224138417]
    goal: [82.7663401707642, 49.45888822228806, -2.8487594156083778]
  - type: unicycle_first_order_0_sphere
    start: [43.991001515703765, 112.9287969623105, 1.0865961025966246]
    goal: [124.92034170425542, 183.01485734381515, 0.8586919916232585]
  - type: unicycle_first_order_0_sphere
    start: [217.67690977139742, 197.69261597907487, 1.5937130176506775]
    goal: [20.038027537667467, 25.7475899951484, -2.413106302275609]
  - type: unicycle_first_order_0_sphere
    start: [89.72049478093066, 36.32861193227923, 2.961814596261779]
    goal: [101.83672339852818, 168.84073497160148, -3.108780979469483]
  - type: unicycle_first_order_0_sphere
    start: [148.14992108718266, 18.63832182130603, 1.8772289751932334]
    goal: [210.9706519505871, 55.28110638702265, 1.3622343452536807]
  - type: unicycle_first_order_0_sphere
    start: [126.32172443811045, 198.80903121186986, 0.839067644403007]
    goal: [210.03378768179778, 144.5458761366574, 1.1754849130173204]
  - type: unicycle_first_order_0_sphere
    start: [35.57367339027491, 145.8950053466262, -1.0840483763964475]
    goal: [34.52811539228215, 107.99917472608077, -0.5272185666788687]
  - type: unicycle_first_order_0_sphere
    start: [65.13938418167503, 47.214691310652185, 0.09517644581054752]
    goal: [169.2209729813261, 108.5663807773861, 2.3035752202675113]
  - type: unicycle_first_order_0_sphere
    start: [146.8713446917126, 125.74734229486627, 0.4538566170065965]
    goal: [22.876699812413154, 63.1091483367304, 0.7017036897754303]
  - type: unicycle_first_order_0_sphere
    start: [2.2769275473549357, 86.5970093299505, -0.8015729697238623]
    goal: [41.06563955001673, 224.5498074841037, 2.308672274281175]
  - type: unicycle_first_order_0_sphere
    start: [56.45871453704424, 47.39346337241616, 1.3716636089169612]
    goal: [19.704552332441693, 215.52616826079944, 2.0575140408689974]
  - type: unicycle_first_order_0_sphere
    start: [166.3656996908103, 12.792859583004185, 0.7422652592637418]
    goal: [0.8995870180660491, 128.0999049079245, -0.2682091177777033]
  - type: unicycle_first_order_0_sphere
    start: [22.426943606795433, 99.55504134097909, -0.9697341070832786]
    goal: [222.30159508320264, 29.818510705926606, -2.478250233772127]
  - type: unicycle_first_order_0_sphere
    start: [46.40475741017319, 187.15824549592733, 1.1362660705774363]
    goal: [79.16530969093088, 41.210808531912654, 2.8753834962433]
