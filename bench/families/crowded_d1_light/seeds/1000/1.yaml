environment:
  min: [0, 0]
  max: [233.75, 233.75]
  obstacles:
    - type: box
      center: [32.16, 126.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.3, 181.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.29, 151.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.65, 191.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.93, 126.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.66, 32.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.25, 141.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.32, 141.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.55, 42.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.52, 42.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.84, 12.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.43, 146.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.38, 27.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.09, 151.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.61, 112.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.95, 166.89]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.23, 82.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.64, 211.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [122.01, 176.76]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.82, 211.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.55, 221.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.78, 231.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.65, 106.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [71.86, 122.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.48, 116.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.3, 226.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.39, 226.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.98, 77.12]
      size: [2.999014, 2.999014]
    - type: box
      center: [117.11, 141.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.58, 231.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.54, 141.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.19, 37.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.51, 196.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.8, 52.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.25, 7.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.77, 47.06]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.43, 146.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [42, 57.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.57, 27.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.59, 211.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.48, 77.03]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.53, 166.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.21, 7.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.4, 82.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.82, 47.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.44, 106.7]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.76, 81.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.41, 171.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.87, 226.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.56, 2.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.85, 66.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.37, 141.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.15, 87.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.78, 17.63]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.39, 117]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.13, 111.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.74, 27.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.35, 46.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.2, 126.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [51.95, 32.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.68, 32.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.15, 201.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.51, 2.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.24, 131.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.69, 27.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.2, 136.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.36, 216.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.25, 211.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.46, 116.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.51, 146.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.76, 216.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.97, 122]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.93, 37.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.75, 2.63]
      size: [2.999014, 2.999014]
    - type: box
      center: [66.97, 52.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.35, 22.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.22, 216.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.27, 27.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.42, 2.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.39, 151.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.17, 116.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.53, 122.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.31, 176.76]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.65, 7.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [61.91, 7.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.42, 47.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.34, 106.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.43, 181.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.73, 47.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.6, 77.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.22, 231.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.25, 42.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.34, 181.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.22, 81.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.52, 176.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.76, 102.06]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.7, 156.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.14, 201.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.39, 201.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.19, 7.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [87, 181.63]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.26, 32.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.1, 196.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.42, 196.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.04, 17.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.53, 7.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.38, 92.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.39, 151.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.19, 37.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [76.85, 22.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.13, 67.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.35, 126.9]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.09, 230.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.2, 181.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.2, 181.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.34, 7.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.5, 171.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.35, 171.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.52, 106.7]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.45, 42.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.32, 216.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.79, 37.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.46, 22.12]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.96, 136.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.91, 226.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.57, 12.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.62, 161.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.26, 231.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.55, 206.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.53, 2.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [117.03, 211.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.11, 106.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.08, 181.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.29, 231.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.04, 42.2]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.74, 181.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.11, 62.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.48, 42.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [117.13, 52.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.42, 116.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.48, 176.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.24, 96.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.9, 156.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.1, 226.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.57, 77.06]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.2, 106.7]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.1, 221.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.12, 206.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.18, 72.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.62, 52.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.75, 171.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.6, 106.92]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.3, 221.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.14, 22.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.93, 146.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.61, 216.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.22, 146.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.41, 231.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.54, 136.88]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.41, 166.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.01, 117.12]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.77, 136.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [61.92, 166.89]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.59, 97.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.62, 42.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.53, 141.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.73, 141.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.55, 32.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.77, 7.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.66, 97.07]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.18, 81.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.03, 96.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.47, 72.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.37, 52.2]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.75, 96.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.4, 117.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.01, 231.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.91, 211.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.3, 87.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.15, 166.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.28, 146.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.3, 37.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.08, 156.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.12, 7.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.91, 67.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.58, 62.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.12, 166.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.09, 2.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.04, 101.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.54, 57.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.93, 96.8]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.47, 161.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.18, 156.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.24, 226.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.58, 226.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.17, 151.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.16, 131.8]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.35, 67.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.15, 82.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.63, 72]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.31, 111.89]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.4, 97.04]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.2, 206.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.87, 42.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.79, 17.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.73, 226.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.34, 2.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.13, 37.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.3, 132.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.49, 176.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.17, 176.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.09, 216.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.94, 52.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.05, 81.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.71, 146.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.33, 52.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.38, 102.04]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.55, 196.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.33, 186.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.2, 151.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.51, 82.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.88, 226.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.67, 151.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.11, 7.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.99, 127.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.42, 111.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.03, 107.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.66, 91.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.22, 32.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.3, 126.8]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.86, 221.07]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.83, 12.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.23, 221.59]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.27, 52.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.2, 191.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.67, 111.76]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.45, 126.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.28, 27.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.3, 111.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.84, 231.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.81, 82.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.22, 206.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [56.93, 7.63]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.25, 12.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.32, 201.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.32, 191.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.35, 86.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.86, 127.04]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.47, 221.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.93, 191.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.13, 112.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.45, 12.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.1, 47.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.52, 61.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [137.02, 121.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.49, 67.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [117.15, 196.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [230.98, 52.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.35, 181.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.65, 17.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.33, 2.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.82, 201.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.61, 216.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.56, 166.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.67, 127.05]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.48, 96.76]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.51, 196.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.35, 116.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.59, 151.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.28, 96.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.54, 102.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.41, 111.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.63, 216.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.6, 186.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.67, 102.2]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.09, 146.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.59, 196.62]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.28, 166.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.67, 42.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.58, 2.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.31, 91.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.16, 32.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.32, 101.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.01, 111.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.16, 67.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.07, 106.96]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.41, 171.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.5, 186.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.33, 161.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.72, 77.07]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.22, 231.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.63, 72.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.84, 87.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.11, 201.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.61, 161.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.48, 116.92]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.61, 151.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.91, 86.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.83, 161.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.63, 121.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.1, 22.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.73, 191.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.58, 7.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.14, 131.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.62, 121.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.51, 196.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.41, 156.9]
      size: [2.999014, 2.999014]
    - type: box
      center: [117.07, 37.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.42, 116.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.33, 221.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.56, 141.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.69, 121.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.12, 81.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.03, 141.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.48, 37.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [61.93, 156.79]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.31, 196.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.79, 136.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.22, 121.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [117.13, 57.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.45, 151.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.4, 221.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.87, 92.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.72, 32.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.1, 221.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.12, 67.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.16, 82.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.73, 71.88]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.64, 146.83]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.27, 42.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.29, 206.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [71.89, 141.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.15, 226.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.92, 191.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.04, 121.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.84, 42.06]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.42, 92.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.9, 201.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [127, 181.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.01, 41.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.48, 146.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.45, 86.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.07, 117.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.3, 141.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.93, 57.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.99, 122.06]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.16, 12.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.97, 176.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.86, 76.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.15, 216.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [122.01, 146.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.75, 52.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.01, 176.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.46, 17.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.31, 186.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.15, 76.85]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.43, 76.88]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.7, 201.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.62, 226.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.37, 221.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.13, 141.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.29, 121.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.45, 112.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.96, 77.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.89, 102.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.19, 92.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [66.91, 191.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.04, 201.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.3, 77.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.51, 17.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.77, 161.88]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.37, 86.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.81, 131.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.82, 206.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.93, 27.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.49, 32.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.44, 62.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.03, 37.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.14, 22.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.74, 122.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.21, 206.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.67, 27.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [51.96, 221.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.63, 221.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.26, 82.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.75, 87.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.13, 22.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.51, 7.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.89, 27.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.34, 47.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.94, 92.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [122.06, 226.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.83, 12.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.51, 17.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.82, 131.92]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.47, 12.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.96, 76.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.54, 136.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.02, 186.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.32, 226.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.38, 226.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.44, 12.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.55, 216.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.45, 92.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.19, 37.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.93, 57.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.4, 161.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.67, 216.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.43, 2.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [107, 161.89]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.2, 47.07]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.11, 191.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.98, 67.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.24, 196.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.98, 121.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.03, 146.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.25, 22.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.35, 176.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.27, 216.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.13, 191.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.34, 37.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.2, 171.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.77, 47.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.06, 211.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.23, 2.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.13, 67.04]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.85, 146.96]
      size: [2.999014, 2.999014]
    - type: box
      center: [66.95, 161.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.28, 136.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.23, 47.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.8, 226.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.09, 111.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.66, 62.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.03, 176.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.04, 226.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [76.91, 226.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.14, 126.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.07, 211.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [76.85, 141.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.3, 22.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.76, 37.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.91, 171.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.62, 62.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.8, 221.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.32, 52.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.69, 126.85]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.12, 12.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.6, 126.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.37, 151.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.46, 87]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.1, 166.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.54, 107.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.51, 126.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.45, 221.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.41, 206.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.76, 136.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.04, 7.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.44, 91.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.91, 12.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.27, 127.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.94, 61.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.26, 142.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [72, 106.79]
      size: [2.999014, 2.999014]
    - type: box
      center: [82, 161.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.87, 156.59]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.48, 191.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.26, 92.06]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.37, 211.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.68, 226.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.43, 62.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.56, 22.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.53, 117.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.91, 96.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.32, 82.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.32, 181.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.76, 82.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.3, 52.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.15, 196.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.46, 51.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.02, 151.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.08, 102.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.82, 211.62]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.15, 106.92]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.8, 156.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.55, 52.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.09, 186.45]
      size: [2.999014, 2.999014]
robots:
  - type: unicycle_first_order_0_sphere
    start: [14.85658911976755, 144.52178861965436, -0.6719392042410979]
    goal: [92.85555357702462, 40.69468732734443, 1.598996793535302]
  - type: unicycle_first_order_0_sphere
    start: [7.263115532739366, 216.58174986291746, -1.2047035216451962]
    goal: [73.06272060499688, 17.85788187170312, -0.9346624064046063]
  - type: unicycle_first_order_0_sphere
    start: [146.33944917254914, 184.09728287827863, -1.9914326589716673]
    goal: [125.43817160626658, 230.03736575473397, -1.8252056820355402]
  - type: unicycle_first_order_0_sphere
    start: [204.29670596532313, 136.9149388784066, -0.4034307282424727]
    goal: [45.54677673895526, 84.42105465459863, 0.00874527559091609]
  - type: unicycle_first_order_0_sphere
    start: [17.943743781804557, 183.75900350451462, 0.6557027556352129]
    goal: [80.66839459547177, 44.366513707382616, 1.0962157894518185]
  - type: unicycle_first_order_0_sphere
    start: [13.079070693982223, 218.60168828705855, 2.4703447344877745]
    goal: [34.7466667063532, 30.12008517364568, 1.345217215569634]
  - type: unicycle_first_order_0_sphere
    start: [110.06048108313634, 52.31623879440822, 1.3717172128315651]
    goal: [51.15870255208648, 71.9136852277712, -2.6688479828492984]
  - type: unicycle_first_order_0_sphere
    start: [152.67554252836993, 39.0429168037174, -1.8427555414284786]
    goal: [58.41265210259075, 169.92926520552285, -1.0456124319722822]
  - type: unicycle_first_order_0_sphere
    start: [24.810276863307866, 78.22095207780292, -1.0180555081349731]
    goal: [111.9349150380317, 193.70884630965526, -1.2900589883126166]
  - type: unicycle_first_order_0_sphere
    start: [14.019204269637719, 185.45164581627813, -1.0772761525813332]
    goal: [123.90657183474353, 133.98208224755285, -0.012789391294837138]
  - type: unicycle_first_order_0_sphere
    start: [62.94733175366539, 135.9196464734407, -0.8356061164606801]
    goal: [107.43163847182275, 152.07382377102195, -2.0727504346990715]
  - type: unicycle_first_order_0_sphere
    start: [63.970630668551344, 150.46264005611118, 1.8000108006165307]
    goal: [118.92033144943726, 192.67843272828586, -2.7057649506914965]
  - type: unicycle_first_order_0_sphere
    start: [128.03433474160863, 66.13541024867341, 0.12475569539571918]
    goal: [109.43970160022603, 52.34054946924324, -0.26952418444070725]
  - type: unicycle_first_order_0_sphere
    start: [71.9436210660129, 183.61434629582868, -0.638291096345788]
    goal: [101.45201245511142, 115.60343625388617, -0.4052161568531041]
  - type: unicycle_first_order_0_sphere
    start: [33.72086925339479, 1.9492495489593975, -2.9325827122585273]
    goal: [86.47142430267154, 196.93744819292823, 2.314859794859899]
  - type: unicycle_first_order_0_sphere
    start: [85.00482065087347, 157.39331433420105, 1.0965955085235075]
    goal: [181.05486553174327, 202.39564514541027, 1.2592800858860356]
  - type: unicycle_first_order_0_sphere
    start: [93.82244590660878, 101.50807430008614, -3.015005094337932]
    goal: [226.79788154094138, 102.04645107308014, -2.5820730279265365]
  - type: unicycle_first_order_0_sphere
    start: [1.522371152959318, 226.77254448470458, 0.2731159019547742]
    goal: [47.85873632264471, 134.26076577932548, -1.3323627877712674]
  - type: unicycle_first_order_0_sphere
    start: [48.8140457859487, 215.4649815455844, -1.0883065517819754]
    goal: [157.68548277520514, 170.74213921987575, -0.15381246065477283]
  - type: unicycle_first_order_0_sphere
    start: [231.68068863248823, 182.62476026956622, 0.5628631738363943]
    goal: [141.99182447042546, 51.194471229438975, 1.0327186208307317]
  - type: unicycle_first_order_0_sphere
    start: [27.85160616739249, 92.70523716097212, 2.4701691231367597]
    goal: [193.67324645639908, 219.26314882163655, 0.8332916977897966]
  - type: unicycle_first_order_0_sphere
    start: [85.4382152096072, 44.77893916231153, 2.1493208881131025]
    goal: [202.94895120868256, 157.30435917245805, 0.20041622108200396]
  - type: unicycle_first_order_0_sphere
    start: [132.92477673778356, 34.57156090089139, -0.8685916217287399]
    goal: [214.59540671365582, 104.82362979658832, 0.7850203552581307]
  - type: unicycle_first_order_0_sphere
    start: [128.7476744357997, 112.43047992813898, -2.9267570818490003]
    goal: [116.75276959797762, 105.7067606912464, 0.41154310093834034]
  - type: unicycle_first_order_0_sphere
    start: [100.25854025699336, 33.830850832168395, -1.4110241000103396]
    goal: [144.137397899973, 34.03988212014716, -0.09158248555941961]
  - type: unicycle_first_order_0_sphere
    start: [189.28913638868713, 229.63956184448438, -2.683348554620061]
    goal: [175.0713027258513, 38.207912170762654, -0.06200038300541211]
  - type: unicycle_first_order_0_sphere
    start: [196.7948575589576, 135.51455383576382, -0.052248061856706496]
    goal: [198.29561133199778, 102.75980028938845, -0.8500755783384446]
  - type: unicycle_first_order_0_sphere
    start: [13.699912846949411, 174.83464234128172, 3.0515538840729928]
    goal: [111.30880325082565, 137.28352991656894, 0.9087710039595516]
  - type: unicycle_first_order_0_sphere
    start: [156.8870580351873, 18.87127568544186, -2.971602926361617]
    goal: [152.81345612822884, 153.02390829605847, -0.7002746691443931]
  - type: unicycle_first_order_0_sphere
    start: [123.42892690259306, 152.177316222718, 3.0559064144449337]
    goal: [104.70794983066871, 109.82444190972058, 1.282794990776555]
  - type: unicycle_first_order_0_sphere
    start: [37.00816146855961, 63.50643055233391, 2.5400936843306656]
    goal: [152.4132888087927, 159.20499312545664, 2.0124122610501365]
  - type: unicycle_first_order_0_sphere
    start: [109.33895847231878, 102.57600999852787, 2.5188161803138662]
    goal: [171.38313159651503, 34.21597024116164, 0.8165072962159563]
  - type: unicycle_first_order_0_sphere
    start: [147.84330763884938, 169.90623784055873, 2.5681595411345173]
    goal: [95.4113123670404, 184.5633103986139, 0.9511166714150825]
  - type: unicycle_first_order_0_sphere
    start: [192.3085231974081, 85.02253422330165, -2.283695621126167]
    goal: [167.19716996164902, 208.56287703945242, 0.26834306508775896]
  - type: unicycle_first_order_0_sphere
    start: [21.37620083040836, 184.3480033593016, -0.14527791100803755]
    goal: [71.15659246507619, 23.262993636713716, 1.132644768716271]
  - type: unicycle_first_order_0_sphere
    start: [230.73597400620295, 209.55884992759775, -2.1925607053493668]
    goal: [215.15231092615528, 225.08231097635394, 2.2800043510119297]
  - type: unicycle_first_order_0_sphere
    start: [160.62195975182667, 231.49154359707956, -1.3937247909418855]
    goal: [131.20711217855182, 40.050193870563405, -0.9624132003379242]
  - type: unicycle_first_order_0_sphere
    start: [123.88207276879618, 207.50145869496112, 2.810423423303445]
    goal: [26.441356526378367, 89.53894333536802, -2.4710181556225077]
  - type: unicycle_first_order_0_sphere
    start: [2.3402289249557846, 178.3186008456445, -1.6297520524909124]
    goal: [148.3653301704823, 68.5552376570105, 1.9766200351070822]
  - type: unicycle_first_order_0_sphere
    start: [66.60782906806087, 198.12330656894218, -2.1793598270349435]
    goal: [158.8287377580689, 116.31735453983258, -2.5386894916829337]
  - type: unicycle_first_order_0_sphere
    start: [96.69820547515054, 179.13972355572588, 2.1020881634667754]
    goal: [133.17494536131233, 123.45108728698816, 1.4714538084992226]
  - type: unicycle_first_order_0_sphere
    start: [106.07875895516901, 27.851393277973052, 0.9996735180944789]
    goal: [102.96395352890929, 209.6935829570703, -2.140944629538181]
  - type: unicycle_first_order_0_sphere
    start: [173.65311738553083, 112.8962320708447, -1.107032058848377]
    goal: [14.456976078665791, 8.913989692711532, 1.357280080763502]
  - type: unicycle_first_order_0_sphere
    start: [158.50015958872288, 196.80852857734763, 1.6769558522554302]
    goal: [221.52259266205922, 85.7947318605704, 2.2270932493863054]
  - type: unicycle_first_order_0_sphere
    start: [79.0189390586891, 122.54398928762068, -2.1492605696892553]
    goal: [60.58404294635677, 24.158048532336228, -2.866905550893948]
  - type: unicycle_first_order_0_sphere
    start: [134.09091398323585, 137.70552440173404, -0.7635809401601383]
    goal: [165.87630609395853, 135.35360398816542, -1.3410172275636112]
  - type: unicycle_first_order_0_sphere
    start: [68.75207189448504, 36.137117400777186, -1.5477490339400195]
    goal: [184.725710625037, 221.9020753746525, -1.7107245715025248]
  - type: unicycle_first_order_0_sphere
    start: [84.72398532593978, 163.96451971017285, -0.3911054386581614]
    goal: [143.76909780059054, 10.343581718251528, -0.07356940851144467]
  - type: unicycle_first_order_0_sphere
    start: [65.43595421461224, 176.0527735305679, -1.8611720582532967]
    goal: [190.5629555734267, 70.33936657905399, 0.29432832844473955]
  - type: unicycle_first_order_0_sphere
    start: [36.705387074116516, 168.9191647802956, 0.49979828878763266]
    goal: [201.55141258293148, 77.21424997155046, 1.38967349953373]
  - type: unicycle_first_order_0_sphere
    start: [202.26904947874746, 195.15480637603605, 0.6959016536361844]
    goal: [118.85664822916203, 84.32063780552886, 2.8642731711830036]
  - type: unicycle_first_order_0_sphere
    start: [138.87756784577923, 231.02575870930943, 2.8063813829299233]
    goal: [133.4371922261336, 39.913792741545464, 1.7442739301811372]
  - type: unicycle_first_order_0_sphere
    start: [140.40223390515848, 76.15218968003678, 2.1012654172948055]
    goal: [191.6745070757089, 45.10153499574321, -1.3579439586471338]
  - type: unicycle_first_order_0_sphere
    start: [88.59284864388049, 184.1363284555873, 0.05361215107529471]
    goal: [71.55207819951984, 45.40863452927714, 0.679308434982723]
  - type: unicycle_first_order_0_sphere
    start: [109.4135512239281, 159.16131203648203, 0.6787543593805165]
    goal: [71.49485611885724, 132.1986893873596, 0.9429968352318925]
  - type: unicycle_first_order_0_sphere
    start: [161.40581664993655, 168.30167040453279, 1.786991069361977]
    goal: [209.76581925654028, 36.30112478911534, 0.19886921626127974]
  - type: unicycle_first_order_0_sphere
    start: [100.86150094552833, 143.67125584468948, 1.0324942822816636]
    goal: [204.8321033382466, 201.664076787808, 1.409604300944161]
  - type: unicycle_first_order_0_sphere
    start: [126.97444448831698, 105.14978749747542, 1.5491185769258378]
    goal: [100.98400311946472, 109.45122102775412, -0.2714317014045511]
  - type: unicycle_first_order_0_sphere
    start: [123.72310624794824, 100.25156546830704, 0.14194814372808828]
    goal: [174.9931392687351, 200.96736104720964, 1.8885209786819237]
  - type: unicycle_first_order_0_sphere
    start: [72.52325142177602, 110.40633301571614, -0.76256462061066]
    goal: [145.9126621484122, 70.46247835228644, -0.09483883972726703]
  - type: unicycle_first_order_0_sphere
    start: [148.51700380180563, 214.80386357550782, -0.11296693571661276]
    goal: [219.43617230615007, 206.84388472259369, -2.995688130251781]
  - type: unicycle_first_order_0_sphere
    start: [37.29308758439281, 152.8695603951978, 0.4428709358222296]
    goal: [84.53178877643334, 30.80978162551535, 2.5308867037110367]
  - type: unicycle_first_order_0_sphere
    start: [141.50756309839343, 116.64849107337601, 2.7572960395383834]
    goal: [178.8129811067534, 159.54140436104564, 1.7995763903026587]
  - type: unicycle_first_order_0_sphere
    start: [12.91646612286087, 62.52262290406953, 0.5378838790157534]
    goal: [198.900273476988, 104.08328575521787, 2.503799671786455]
  - type: unicycle_first_order_0_sphere
    start: [217.31145515373953, 199.79190804602152, 2.169748373365577]
    goal: [4.455754516640947, 134.61903042123095, 2.603464955578799]
  - type: unicycle_first_order_0_sphere
    start: [157.66548544347503, 39.56892634129492, 2.4756475271086558]
    goal: [175.30870564674373, 148.08871997016075, -0.5948382502350076]
  - type: unicycle_first_order_0_sphere
    start: [143.09227399911498, 56.59346088163689, 1.8912621703939339]
    goal: [29.462242862832156, 118.18811009511523, -2.616510264121013]
  - type: unicycle_first_order_0_sphere
    start: [97.31869109965513, 162.93589317413614, -0.9828308652096287]
    goal: [109.00845250456777, 88.31684719666154, -0.31264895338563337]
  - type: unicycle_first_order_0_sphere
    start: [152.89397459687422, 208.96556492311578, 2.8740917969822313]
    goal: [135.66760198762574, 140.24588552496962, 2.5778560848978573]
  - type: unicycle_first_order_0_sphere
    start: [175.69168164104434, 169.19102615108952, -1.5086933757368404]
    goal: [229.7538028296912, 209.94015893172647, -1.4599759920394584]
  - type: unicycle_first_order_0_sphere
    start: [121.4432038903168, 190.437011542134, 2.2141945011263813]
    goal: [76.57176058675272, 85.30190581098412, -2.553627423167594]
  - type: unicycle_first_order_0_sphere
    start: [227.9223348902586, 123.76665319820982, -0.6849648996010207]
    goal: [127.25444361599884, 176.95066026562182, 2.9327547943035404]
  - type: unicycle_first_order_0_sphere
    start: [194.0046122078873, 103.40789859648086, 0.7385401373292355]
    goal: [219.24028235684014, 186.7135881264041, -2.0911937292937184]
  - type: unicycle_first_order_0_sphere
    start: [46.329131831227386, 177.26327637224074, -2.794992226400857]
    goal: [157.30016623439695, 22.588972738812966, 2.1125898265184055]
  - type: unicycle_first_order_0_sphere
    start: [60.55022296268836, 92.34727820506916, -0.5039884480999577]
    goal: [84.28000518726316, 126.50033723963017, -0.20796351455261597]
  - type: unicycle_first_order_0_sphere
    start: [159.81355778259004, 34.44162517852149, -1.3642839175358519]
    goal: [95.11825330234987, 161.42375444068887, 1.8510905390814871]
  - type: unicycle_first_order_0_sphere
    start: [85.05856637398765, 2.6244799506438077, 2.4578381415325445]
    goal: [108.27339020431572, 105.49413465560336, -1.7481321408572468]
  - type: unicycle_first_order_0_sphere
    start: [104.63476289115802, 151.44403258198867, 0.3657686462732701]
    goal: [22.707745407584284, 89.94372619695329, -0.019196067697922814]
  - type: unicycle_first_order_0_sphere
    start: [230.72610616307475, 207.08420531252824, -2.0219577577104753]
    goal: [165.8728909414405, 83.44036541615837, -2.1442921681286875]
  - type: unicycle_first_order_0_sphere
    start: [178.40123934332755, 6.924871365273355, 0.7940856967044132]
    goal: [26.898727844028063, 165.18887583430268, 1.4725926530589115]
  - type: unicycle_first_order_0_sphere
    start: [194.7324921729058, 53.78453691248895, -1.4707064201394557]
    goal: [164.62871527914052, 211.76166321743543, -2.4694060434048644]
  - type: unicycle_first_order_0_sphere
    start: [28.20197969566904, 91.84448373114381, -1.3747076850748468]
    goal: [132.6028521257168, 107.3855695469699, -0.6830199269886794]
  - type: unicycle_first_order_0_sphere
    start: [207.1428682818403, 137.53862147841318, -0.7984959197233268]
    goal: [130.97410100344106, 76.3561990828934, 2.4178764320452437]
  - type: unicycle_first_order_0_sphere
    start: [73.21702134183104, 214.28634875886277, 1.1183137984020997]
    goal: [71.1313787670261, 87.21104159184601, 2.1643992066980084]
  - type: unicycle_first_order_0_sphere
    start: [23.68359330328091, 164.64639820308236, 0.3672464699222582]
    goal: [107.32240437192783, 130.49509610149096, -2.413529686724662]
  - type: unicycle_first_order_0_sphere
    start: [102.50362804720632, 164.56878146082698, 2.5066954246993873]
    goal: [72.68941970617135, 61.47839210556452, -2.7283156411147003]
  - type: unicycle_first_order_0_sphere
    start: [68.20159776836111, 79.63720573762829, 1.7267170749720862]
    goal: [219.18702044133047, 18.30977416841426, -1.6700840785088067]
  - type: unicycle_first_order_0_sphere
    start: [178.95331283762965, 97.73518667362481, 0.7547816862028607]
    goal: [131.82329137448943, 230.44891844201433, -1.7931445228535676]
  - type: unicycle_first_order_0_sphere
    start: [145.3581915701664, 77.41805270024008, 1.0810708440573675]
    goal: [40.8853208947992, 43.5112810987765, -0.31841448686814156]
  - type: unicycle_first_order_0_sphere
    start: [183.70560568104145, 175.41492459711645, 1.4224200633381292]
    goal: [161.46700654825992, 88.44831670018826, 2.3874458910981042]
  - type: unicycle_first_order_0_sphere
    start: [155.41085130876831, 151.11873435028662, -2.5005543834169175]
    goal: [91.60910393088935, 135.34964712792467, -0.4338545339358735]
  - type: unicycle_first_order_0_sphere
    start: [92.25736663194913, 197.3710421776455, -2.3299329127670934]
    goal: [80.78669465517743, 128.41999511120844, 2.6617983057193157]
  - type: unicycle_first_order_0_sphere
    start: [223.88870089668276, 157.7153121993386, -3.0390357829103958]
    goal: [172.85834634379418, 17.518106471076074, -2.6847097265230246]
  - type: unicycle_first_order_0_sphere
    start: [162.41976773635344, 47.11468922699901, 0.017963808417660765]
    goal: [14.303652238702915, 123.23029496019564, 0.13130529314965989]
  - type: unicycle_first_order_0_sphere
    start: [220.09381335732562, 127.87031708836992, 1.1429632721102525]
    goal: [67.16263815309898, 57.81785092014673, -1.1254241960934306]
  - type: unicycle_first_order_0_sphere
    start: [1.5064903986141112, 34.8649172830537, -1.4860464177472523]
    goal: [52.22694344020604, 168.80303942692177, 2.6277960933508266]
  - type: unicycle_first_order_0_sphere
    start: [69.96079963582764, 113.44097631970972, -0.9911748444676753]
    goal: [142.50136772228473, 210.50599155975095, -2.67098836790201]
  - type: unicycle_first_order_0_sphere
    start: [219.36309135921252, 33.94637180669159, -2.714289579080286]
    goal: [204.42684768762854, 188.37947997651537, -0.7546695463988611]
  - type: unicycle_first_order_0_sphere
    start: [196.5334186453776, 41.4315606315387, -2.8089549594224903]
    goal: [91.60759713436569, 92.1885486679481, -0.38810940539781846]
  - type: unicycle_first_order_0_sphere
    start: [81.77597152717493, 194.39771975307073, 1.2332069112883328]
    goal: [120.50536424522504, 19.112065072472497, 1.841795451628399]
  - type: unicycle_first_order_0_sphere
    start: [202.71942522682988, 110.70516774375321, -1.549507915763383]
    goal: [202.20198761115353, 221.67915977179058, -2.6434145339801054]
  - type: unicycle_first_order_0_sphere
    start: [46.2254064068876, 38.40837583225953, -1.8489429626945906]
    goal: [110.65348196836523, 168.27113593736607, -1.4549115178117507]
  - type: unicycle_first_order_0_sphere
    start: [46.73190758243699, 125.4092788064972, -1.4918244349218872]
    goal: [17.772141907326958, 164.53009352875483, 1.6103957807664617]
  - type: unicycle_first_order_0_sphere
    start: [213.33284387756555, 155.60027951867852, 2.801372610604324]
    goal: [104.47970619326784, 54.52397649568408, 1.0789844887356335]
  - type: unicycle_first_order_0_sphere
    start: [216.3350732415593, 228.55951293498367, -0.13432701982209405]
    goal: [230.04051857667307, 6.21505901672723, -2.4993756210270512]
  - type: unicycle_first_order_0_sphere
    start: [218.01133061710811, 24.95787615705355, 3.0052900422907465]
    goal: [138.72403904031003, 58.41411993176439, -1.334117709102327]
  - type: unicycle_first_order_0_sphere
    start: [221.67958535910108, 232.40128676146088, 1.4237768381500748]
    goal: [231.0741979231369, 56.90114274730558, -0.7321709678797341]
  - type: unicycle_first_order_0_sphere
    start: [171.99614764974228, 60.14098748798701, -2.6712297594131513]
    goal: [44.167574438916986, 139.88300074319517, -0.6595794959399051]
  - type: unicycle_first_order_0_sphere
    start: [56.98542284035501, 109.71301560479084, 1.8819369992357355]
    goal: [115.1426346214016, 133.24684815687885, 2.5589925521050123]
  - type: unicycle_first_order_0_sphere
    start: [127.87928871567009, 231.6961447769239, -3.005372322144007]
    goal: [166.92038363531483, 179.20330129129633, 2.080560426516377]
  - type: unicycle_first_order_0_sphere
    start: [200.17285324910583, 138.52810209201076, -2.443300967955572]
    goal: [66.70277431699945, 224.48357527536223, 2.451133581497081]
  - type: unicycle_first_order_0_sphere
    start: [147.7565461083854, 113.9822429216711, 1.4129141455345309]
    goal: [88.35730644708225, 185.20277831071428, -3.043515686962524]
  - type: unicycle_first_order_0_sphere
    start: [167.69087615388784, 109.29780512808361, 0.5108019402387369]
    goal: [202.72766309487494, 100.37558115499665, -1.8484098661113457]
  - type: unicycle_first_order_0_sphere
    start: [173.71886414759393, 139.80224204521227, 1.5363158342018854]
    goal: [50.16745608498185, 37.16511197285938, 2.899990998023384]
  - type: unicycle_first_order_0_sphere
    start: [124.89754867842706, 4.992902678822489, 2.1980471644567237]
    goal: [167.02765039714168, 223.46227051368834, 2.962392805406992]
  - type: unicycle_first_order_0_sphere
    start: [200.50833752397216, 27.61484833479007, -2.681724834555555]
    goal: [129.4889107388754, 68.9957131669162, 1.6829851291874647]
  - type: unicycle_first_order_0_sphere
    start: [2.603304167941349, 137.21961704360334, 1.8094678651756597]
    goal: [27.58733322623929, 111.91429881445417, -2.5746803476755082]
  - type: unicycle_first_order_0_sphere
    start: [136.91776083892304, 196.94783310891492, -1.261099913941419]
    goal: [35.189882712973855, 222.42295752240364, 2.2430100170823133]
  - type: unicycle_first_order_0_sphere
    start: [11.915865096915239, 128.53396899016354, -2.5998957827208167]
    goal: [209.44683380808908, 222.4119223618678, 0.5100486011755856]
  - type: unicycle_first_order_0_sphere
    start: [175.11402304373456, 25.195564492494785, 1.8304315085962957]
    goal: [155.17617605016008, 101.17298822887938, 0.4476567812926371]
  - type: unicycle_first_order_0_sphere
    start: [69.44784686410146, 224.17264324095967, -2.6011160453858784]
    goal: [7.1574939033071505, 171.3038017646419, 0.6906461238107924]
  - type: unicycle_first_order_0_sphere
    start: [30.62037543149767, 30.526785519630046, -3.0025746687635704]
    goal: [77.10833021681702, 74.19321593010542, -1.0971459270457342]
  - type: unicycle_first_order_0_sphere
    start: [192.1280246750303, 175.2114816844113, 0.22602505787768346]
    goal: [122.35880921479576, 232.71544468759106, 0.6863574289632619]
  - type: unicycle_first_order_0_sphere
    start: [46.92660070764334, 145.39749513119622, -1.7948473882486897]
    goal: [155.5624611128369, 52.9600177728074, 0.39122881881106286]
  - type: unicycle_first_order_0_sphere
    start: [121.85040482634707, 168.31467559986595, -0.33083040103676664]
    goal: [42.40712410810782, 177.65123454703559, -0.6295668791156168]
  - type: unicycle_first_order_0_sphere
    start: [224.9782284506519, 211.520554556193, -2.469401699070278]
    goal: [195.3745940400545, 166.366258510956, 1.9571087792437476]
  - type: unicycle_first_order_0_sphere
    start: [208.185795720259, 105.34089959425552, -2.25972911371498]
    goal: [89.74423423510204, 134.7680141287131, -2.846096829659606]
  - type: unicycle_first_order_0_sphere
    start: [187.566243989747, 69.1399565054748, -2.84217788125764]
    goal: [144.59913176343025, 147.7710718983448, -1.0631234169001127]
  - type: unicycle_first_order_0_sphere
    start: [218.93412118593923, 46.342386922458324, -1.2107445142055553]
    goal: [164.98889905132265, 215.34729226542495, 0.7725891538708654]
  - type: unicycle_first_order_0_sphere
    start: [40.179009508872355, 45.02230511553095, -1.6898116127998468]
    goal: [65.45309415555036, 3.601027343818187, 0.27958575641277683]
  - type: unicycle_first_order_0_sphere
    start: [199.86854410174902, 30.338974414076088, 2.5933669517947626]
    goal: [166.115592661141, 181.01633916120963, -1.2728818296613218]
  - type: unicycle_first_order_0_sphere
    start: [21.841812654976163, 2.7986019061309624, -1.7339014785935347]
    goal: [162.571615441181, 206.69886981628827, 0.6564914138006275]
  - type: unicycle_first_order_0_sphere
    start: [115.5242178918448, 132.36341838592185, 2.5638696788313604]
    goal: [51.4727867458818, 54.75314234639452, -2.877661431060263]
  - type: unicycle_first_order_0_sphere
    start: [73.70779281968811, 153.1811649365076, 0.44949440652553374]
    goal: [19.107858150058327, 209.67120887642687, -0.13022909489165624]
  - type: unicycle_first_order_0_sphere
    start: [37.38139855784977, 131.8624204029162, 2.1532542425855308]
    goal: [17.575838155225576, 23.86657695709436, -1.470861834081611]
  - type: unicycle_first_order_0_sphere
    start: [173.5019164371017, 77.21494490814794, 1.4071463150291779]
    goal: [94.78973398258373, 10.007213727462272, 1.6932571629051019]
  - type: unicycle_first_order_0_sphere
    start: [46.971647505853205, 9.201681454502262, 2.8229978319078812]
    goal: [138.86531095887733, 29.031076589539015, 0.6786016548758567]
  - type: unicycle_first_order_0_sphere
    start: [59.21697473806196, 136.62924468433994, 2.5547419397038817]
    goal: [149.1633863883014, 106.77105928903019, -2.646309855910008]
  - type: unicycle_first_order_0_sphere
    start: [27.606805586574367, 223.80945016933393, 1.044288428699888]
    goal: [5.295243634712432, 78.78424510890638, 0.49077114197837357]
  - type: unicycle_first_order_0_sphere
    start: [76.962804435601, 122.40963856044456, -0.25281602213853605]
    goal: [58.974049039935956, 192.5680998791031, -1.4349514450812269]
  - type: unicycle_first_order_0_sphere
    start: [222.38746395636392, 69.0101940796761, -2.5499704593997112]
    goal: [6.945294129324491, 17.692373802400347, -1.1959276804294592]
  - type: unicycle_first_order_0_sphere
    start: [183.27087754199144, 169.90008241548398, -2.9413363651602684]
    goal: [215.9822837041155, 67.90227884222432, -2.3155801924984627]
  - type: unicycle_first_order_0_sphere
    start: [50.51479775908701, 159.67605479024945, -1.5555366400733046]
    goal: [178.99227037757154, 74.75766653977921, 1.148154597024372]
  - type: unicycle_first_order_0_sphere
    start: [45.191562170686765, 67.5678568849991, -0.845484760703815]
    goal: [222.10235486654258, 138.86057322481702, -1.4538200759076216]
  - type: unicycle_first_order_0_sphere
    start: [121.83866875890924, 100.83120673849336, -1.574101195362222]
    goal: [6.95741224129922, 32.56582019466924, -2.962943269537724]
  - type: unicycle_first_order_0_sphere
    start: [109.08238584495116, 31.647663367847358, 2.452943490015051]
    goal: [193.86853678197596, 160.7068373409463, 0.4078655291703246]
  - type: unicycle_first_order_0_sphere
    start: [104.39838558856474, 63.104244555532944, 1.5450556502559678]
    goal: [223.21757231887315, 79.75510631988327, -0.35264710429516466]
  - type: unicycle_first_order_0_sphere
    start: [46.52498449603821, 89.45477503970109, -2.854681550687391]
    goal: [158.5790545851184, 102.32223582008345, 1.4946501414322606]
  - type: unicycle_first_order_0_sphere
    start: [144.03443928804572, 31.881787512816807, -2.9514623496421555]
    goal: [112.49983310232615, 72.73739352923899, -1.6042947420964664]
  - type: unicycle_first_order_0_sphere
    start: [32.95265779590468, 84.19948276427134, 1.023886919106599]
    goal: [64.81369317933547, 40.859926874605755, 2.9452196436502893]
  - type: unicycle_first_order_0_sphere
    start: [124.0258185890878, 211.66893172523206, 2.6244459659826687]
    goal: [22.743209708404088, 212.13959547745972, 2.4500118588935624]
  - type: unicycle_first_order_0_sphere
    start: [13.617711789236472, 25.880695331126926, -1.8885849113071842]
    goal: [168.87761405659376, 37.96199765520207, -2.5062858508182893]
  - type: unicycle_first_order_0_sphere
    start: [126.84630463031172, 43.15848730170483, 2.7378632553259745]
    goal: [41.302969914678364, 68.19325347198591, 2.1342760736033384]
  - type: unicycle_first_order_0_sphere
    start: [197.7220710212176, 115.93284577743353, 0.6438623185679857]
    goal: [152.86168704789924, 156.1820731458738, 1.0555667292050446]
  - type: unicycle_first_order_0_sphere
    start: [115.6838477539388, 118.12962118757055, -2.5120501999031557]
    goal: [224.90715831989294, 137.33532713296034, 1.4589479488407022]
  - type: unicycle_first_order_0_sphere
    start: [182.32070296734173, 173.45049873008884, 1.4857123072114158]
    goal: [210.9268629266931, 41.926694672246185, 2.6826129377265566]
  - type: unicycle_first_order_0_sphere
    start: [219.1013766881, 99.84263489733206, -2.0667972579150957]
    goal: [136.48213757251892, 143.08738740289985, 1.633962701132753]
  - type: unicycle_first_order_0_sphere
    start: [112.44982318635644, 96.6693093026696, -0.27235925619143586]
    goal: [7.310334966005835, 158.93389008291484, 2.859371902210863]
  - type: unicycle_first_order_0_sphere
    start: [207.21873985032298, 144.48621289222157, -0.37278230930925504]
    goal: [150.69029978889745, 2.945484265091413, 0.4070524884292914]
  - type: unicycle_first_order_0_sphere
    start: [173.7366645149369, 149.04149964255774, -2.70618762744369]
    goal: [17.598792165284433, 143.90442396227525, 0.7014319099511366]
  - type: unicycle_first_order_0_sphere
    start: [24.839865731791935, 143.8152770150849, -0.5725310022892041]
    goal: [7.081547078783147, 110.32285478769228, 0.4948919726784715]
  - type: unicycle_first_order_0_sphere
    start: [164.04716848857825, 22.31753615152471, -0.625269930700076]
    goal: [75.14089068494074, 115.87259911823908, 0.922768959286107]
  - type: unicycle_first_order_0_sphere
    start: [131.6577232689088, 89.85123830048337, 1.9777866941525666]
    goal: [155.52116213164751, 154.9227962612744, -0.0726703091205736]
  - type: unicycle_first_order_0_sphere
    start: [183.8855625360266, 73.36312352494902, 0.5839324004374782]
    goal: [84.5185363687345, 75.17378557283627, -3.0574359386791587]
  - type: unicycle_first_order_0_sphere
    start: [103.02026264980019, 89.07661613611499, 0.4335880342099778]
    goal: [204.79801112060593, 138.13918718758813, 2.375030284691416]
  - type: unicycle_first_order_0_sphere
    start: [94.1280263297764, 45.09272289592611, 2.9322019821005467]
    goal: [164.61560480331556, 196.30227579605454, -0.5826756819712027]
  - type: unicycle_first_order_0_sphere
    start: [86.71117241652885, 159.308353742167, -1.2959077606005545]
    goal: [121.65851821365892, 138.95475959974888, 0.71539874266603]
  - type: unicycle_first_order_0_sphere
    start: [56.73985374333273, 10.76649897267103, 0.2693248547875964]
    goal: [186.12364012566852, 89.59630859543698, -0.9008566836235405]
  - type: unicycle_first_order_0_sphere
    start: [47.25830207099395, 221.90936743112698, -2.043684789677916]
    goal: [141.62473340655495, 134.45680908704017, -1.425781531496896]
  - type: unicycle_first_order_0_sphere
    start: [104.75467231724718, 33.633106150029505, -1.5841122272167008]
    goal: [176.63924077221975, 176.85651927642155, -0.29815825842676746]
  - type: unicycle_first_order_0_sphere
    start: [4.885018820868582, 227.35138075921424, -1.0181356552770318]
    goal: [19.51520222783406, 31.23257132853795, -0.22417855709438594]
  - type: unicycle_first_order_0_sphere
    start: [6.307622445907079, 54.17200415700908, -3.020800193691124]
    goal: [80.8881965474754, 110.9597879321035, 2.1556532254636016]
  - type: unicycle_first_order_0_sphere
    start: [83.00530480182144, 3.3312837389120236, 2.928020541876612]
    goal: [24.189448777024136, 76.01190753845182, 1.4963898857562095]
  - type: unicycle_first_order_0_sphere
    start: [48.71829650488282, 30.641663078489607, -2.0077716898363653]
    goal: [155.17666784606809, 5.241509023831994, 1.4896551987685651]
  - type: unicycle_first_order_0_sphere
    start: [10.465390352811239, 128.89428994971453, 1.16964776629957]
    goal: [118.37008290500894, 31.451639776569223, 1.914396811372863]
  - type: unicycle_first_order_0_sphere
    start: [54.5975751879384, 80.54296212181379, 0.08936823313290043]
    goal: [135.02339030444952, 83.0806863990536, -1.764938488585456]
  - type: unicycle_first_order_0_sphere
    start: [13.461728494509101, 147.92358838513852, 2.5199671670051282]
    goal: [69.8163562205614, 31.944578279540348, -0.8220070255122973]
  - type: unicycle_first_order_0_sphere
    start: [129.6851423968456, 55.515542926708086, 2.3093056787462425]
    goal: [228.16240093017848, 51.90678054030962, -1.7069647297883654]
  - type: unicycle_first_order_0_sphere
    start: [231.80331465711384, 12.446501143601209, -2.535686523464028]
    goal: [182.92397481163863, 89.49724461246224, -2.100512504246045]
  - type: unicycle_first_order_0_sphere
    start: [66.42524670052423, 104.3937307825768, -0.32979720501619036]
    goal: [207.13247105360773, 185.28422889092613, -2.617885182866593]
  - type: unicycle_first_order_0_sphere
    start: [129.02066297960732, 208.54577327250632, 1.443999031188218]
    goal: [202.151303364226, 81.38528391080663, -2.3528790355263283]
  - type: unicycle_first_order_0_sphere
    start: [114.63613636810743, 86.41509554569484, 2.874468577507498]
    goal: [84.38862405298102, 130.07445798628044, 2.3159152410095514]
  - type: unicycle_first_order_0_sphere
    start: [210.21628228190846, 150.22442278946403, 2.221358693794066]
    goal: [211.37346716722587, 196.91495435128294, -0.4826665484608945]
  - type: unicycle_first_order_0_sphere
    start: [97.86902069062991, 84.39264362524209, -0.9996684446523467]
    goal: [200.59899854141483, 7.993400828680467, -1.3416748953694704]
  - type: unicycle_first_order_0_sphere
    start: [47.082864931857664, 163.19213917869, 1.3959486812979867]
    goal: [62.8024427772397, 130.63530488052524, -0.2800951554222326]
  - type: unicycle_first_order_0_sphere
    start: [100.27568022307673, 107.14334180690466, -2.926984576946222]
    goal: [178.60760553610805, 223.26926312727142, -0.16324364173041905]
  - type: unicycle_first_order_0_sphere
    start: [142.41586002706737, 90.86051248356111, -0.36730045749961304]
    goal: [178.83085407392247, 233.11628201628366, -2.7460050266558866]
  - type: unicycle_first_order_0_sphere
    start: [113.56791915949991, 56.6806914445081, 1.2071763302566385]
    goal: [120.03409853986835, 13.9861161037389, -1.2608246094902724]
  - type: unicycle_first_order_0_sphere
    start: [32.027707006012655, 12.162680548731142, -2.3637479183558834]
    goal: [122.49261580248233, 190.7173392029264, 1.181430693551457]
  - type: unicycle_first_order_0_sphere
    start: [50.835311138803334, 144.94423492222916, -0.44034394379002073]
    goal: [88.36480816670166, 101.4259716288127, 0.028865996659688253]
  - type: unicycle_first_order_0_sphere
    start: [143.7024489481623, 96.94371450476889, -1.4359314927215947]
    goal: [14.371642609838766, 118.49843495864373, 1.0609940349034126]
  - type: unicycle_first_order_0_sphere
    start: [41.403226360583396, 73.1717179019619, -0.2525744877086278]
    goal: [90.25721178456496, 21.794987398563727, -0.7889529261166444]
  - type: unicycle_first_order_0_sphere
    start: [11.95604784356773, 177.23498312808442, 2.1593462942648003]
    goal: [9.127250866955762, 22.774421866358676, 1.7375694467318095]
  - type: unicycle_first_order_0_sphere
    start: [221.33570841789827, 48.60436275810221, 0.7476895430571933]
    goal: [222.05123455660117, 129.1611954003337, 0.8642648346906983]
  - type: unicycle_first_order_0_sphere
    start: [227.0610114842426, 15.822807871606557, 2.6324655615410872]
    goal: [163.43172370062825, 198.7959663228007, -0.34226184948999094]
  - type: unicycle_first_order_0_sphere
    start: [192.17967154204405, 30.87891158300136, -2.354344359048576]
    goal: [207.8330298920587, 204.92641646593083, 0.8467746125770126]
  - type: unicycle_first_order_0_sphere
    start: [228.79701736915302, 67.77024496119162, -2.173276198070335]
    goal: [88.04895897456203, 156.65107989783314, 0.04438981975458933]
  - type: unicycle_first_order_0_sphere
    start: [63.55793822719535, 124.30374392878629, 1.042595811212923]
    goal: [50.0301936238547, 180.6248512834954, 3.0928963629355577]
  - type: unicycle_first_order_0_sphere
    start: [165.78861706470624, 81.90441557975188, 0.6790148614485587]
    goal: [59.658015747202406, 15.260788329769428, -0.4322579168649803]
  - type: unicycle_first_order_0_sphere
    start: [188.5457513080839, 89.46662052970682, 1.4060003754419688]
    goal: [151.09581621503438, 190.1816984850288, 2.111586391066699]
  - type: unicycle_first_order_0_sphere
    start: [77.15256473245138, 209.63380661631268, -1.7888751167308838]
    goal: [204.90903787238773, 110.34322214713792, 1.158383516228973]
  - type: unicycle_first_order_0_sphere
    start: [142.52581845949518, 143.34037101431565, 0.13526943637472932]
    goal: [214.21548802028283, 25.639455504413917, -2.408337853867444]
  - type: unicycle_first_order_0_sphere
    start: [226.49532998021823, 44.93690919485249, 1.3603148703104857]
    goal: [101.38804697700164, 184.01504374855372, 2.8538830574555236]
  - type: unicycle_first_order_0_sphere
    start: [94.29917882106407, 225.3959542873582, -0.9272911456844035]
    goal: [67.87742855381627, 77.15516414315503, 0.32698559104078484]
  - type: unicycle_first_order_0_sphere
    start: [159.2697464539131, 4.621203797352613, -1.5201418941975442]
    goal: [79.53971975229072, 150.12437798097815, 0.5732699117382465]
  - type: unicycle_first_order_0_sphere
    start: [23.528327230889925, 232.9552013730901, 0.8195319172392352]
    goal: [147.52855223799128, 106.10776146600661, -2.277446048015181]
  - type: unicycle_first_order_0_sphere
    start: [177.93063937064855, 16.132329403475598, -1.6644593464399224]
    goal: [30.91234125941184, 116.13868113142738, 1.0113199582160624]
  - type: unicycle_first_order_0_sphere
    start: [159.32678864757884, 202.206540610905, 2.401016566838665]
    goal: [181.37000538933378, 97.74923636343834, -0.023899161511609535]
  - type: unicycle_first_order_0_sphere
    start: [66.5664572276176, 95.21751166527132, -2.651298980496972]
    goal: [231.95520315976637, 59.52272800897225, 2.6828140603148567]
  - type: unicycle_first_order_0_sphere
    start: [88.5450721683993, 107.83323393483397, 2.9566219364345345]
    goal: [36.2884928992856, 60.960066369612306, 2.727793429930917]
  - type: unicycle_first_order_0_sphere
    start: [170.98799913370183, 138.74873285112594, 3.0986189437516645]
    goal: [205.18296042701743, 66.92161688327144, 2.0156091842028507]
  - type: unicycle_first_order_0_sphere
    start: [86.9776294947113, 48.36782439076342, -1.6279705693922435]
    goal: [18.107624001492223, 85.48689586576964, -0.7397036246238726]
  - type: unicycle_first_order_0_sphere
    start: [161.69986135473155, 124.21636993049746, -1.4758150268157264]
    goal: [57.858415406533396, 212.0053627489009, -2.927586542711043]
  - type: unicycle_first_order_0_sphere
    start: [14.843936047069027, 159.2743596081252, 0.4958569323044979]
    goal: [46.8260867990803, 151.51007346105484, 1.1563659797313068]
  - type: unicycle_first_order_0_sphere
    start: [28.9800189148894, 59.142385414317815, -1.1670862832504962]
    goal: [81.50354915249765, 48.255680645821734, -1.1499714803443986]
  - type: unicycle_first_order_0_sphere
    start: [80.32935571332135, 166.9042770210248, 2.005068650240468]
    goal: [141.68799600732743, 115.3912457483155, -2.3977520284688847]
  - type: unicycle_first_order_0_sphere
    start: [151.88965453612582, 54.75684615247663, 1.8560975614933906]
    goal: [48.529072069441554, 36.30177640070969, -2.3989332227385534]
  - type: unicycle_first_order_0_sphere
    start: [88.36409227296865, 132.64514729555705, 2.318216780155411]
    goal: [210.48543679798743, 73.44701661712841, 2.7189676669590597]
  - type: unicycle_first_order_0_sphere
    start: [41.9251745499617, 178.92700370252783, 2.460917615005288]
    goal: [21.768894417914108, 190.39557757066785, 1.3036119153450851]
  - type: unicycle_first_order_0_sphere
    start: [186.71515063073852, 70.57985698068207, 0.2116595923657707]
    goal: [2.0622642506703084, 143.25305458303555, -1.2943732714308551]
  - type: unicycle_first_order_0_sphere
    start: [68.78764992721781, 45.17826918628231, -1.877142053223974]
    goal: [80.45747066067374, 178.436119488012, -0.8278231291987641]
  - type: unicycle_first_order_0_sphere
    start: [48.14815342225122, 172.458415725699, -1.9619086233085268]
    goal: [171.09654687866265, 168.32321994264817, 0.9679682034289794]
  - type: unicycle_first_order_0_sphere
    start: [187.41687380119046, 87.45402669971124, -1.3647016879942837]
    goal: [182.8475023899496, 108.0570517776622, 0.49403726433097006]
  - type: unicycle_first_order_0_sphere
    start: [99.83001947546947, 30.579129642048944, 2.3800966285502785]
    goal: [93.48163552673034, 35.139536330804944, 2.514159311156229]
  - type: unicycle_first_order_0_sphere
    start: [99.89311171306382, 82.37485438063065, -2.7097750875014417]
    goal: [146.49786642980305, 50.83305086470142, -2.3280727883646213]
  - type: unicycle_first_order_0_sphere
    start: [26.46634446884966, 189.7219163486423, 0.8719861191754497]
    goal: [91.80440972830093, 224.80800133685986, -2.2587034719678085]
  - type: unicycle_first_order_0_sphere
    start: [174.49256866992474, 3.7333270398181737, 2.9591984324079723]
    goal: [22.594803765565423, 168.92749915600183, 0.616128721467498]
  - type: unicycle_first_order_0_sphere
    start: [36.0563761894231, 12.888888184207142, -1.4275734029025335]
    goal: [52.61148033161158, 41.96874606677914, 2.7596493002276574]
  - type: unicycle_first_order_0_sphere
    start: [106.85116233234807, 74.87050480250713, 1.7946031527865607]
    goal: [155.82876730663955, 71.49863842320688, -2.7663723083339105]
  - type: unicycle_first_order_0_sphere
    start: [231.48566921509956, 26.634434317223715, 0.4300838568337264]
    goal: [24.45430797097294, 69.39662145467032, 2.406490062873651]
  - type: unicycle_first_order_0_sphere
    start: [133.0734248997746, 74.23665329601046, 1.0717041804305207]
    goal: [49.15483662433295, 33.383558777840285, -1.844308495880774]
  - type: unicycle_first_order_0_sphere
    start: [69.16082295767181, 189.3037836257437, 2.6789849092684186]
    goal: [25.47683095208321, 43.06850185110714, 0.7813773133558093]
  - type: unicycle_first_order_0_sphere
    start: [146.24028032511617, 177.23171677133303, 3.046544497215277]
    goal: [38.78422319411396, 26.171794429270882, 0.07242761686848542]
  - type: unicycle_first_order_0_sphere
    start: [47.838646900380134, 161.56831432496426, 2.2392311204782587]
    goal: [44.65777559925811, 221.11701231481192, 2.8081202682137105]
  - type: unicycle_first_order_0_sphere
    start: [2.9599418532806423, 42.89990787492926, -2.926185808736234]
    goal: [154.1428881860654, 103.22815105371123, 1.460898332371011]
  - type: unicycle_first_order_0_sphere
    start: [121.953457542594, 29.9219447041751, -2.460407249814219]
    goal: [146.21354874636015, 59.437603982714656, -0.5838969574031587]
  - type: unicycle_first_order_0_sphere
    start: [172.95994633258206, 75.56891028265885, 0.9513831361912546]
    goal: [65.70024377994572, 209.59889336697998, -0.8089488487760081]
  - type: unicycle_first_order_0_sphere
    start: [105.02233059688326, 205.00383228880017, 1.2987307047470544]
    goal: [21.331793460228354, 68.60012347534659, -1.7910932638223456]
  - type: unicycle_first_order_0_sphere
    start: [3.6405893216299594, 64.35825921174134, 0.2429463844917774]
    goal: [159.4516631699055, 75.37152361650617, -0.12373193193291776]
  - type: unicycle_first_order_0_sphere
    start: [93.09961741398942, 100.6263579500792, 0.027736120719684454]
    goal: [54.70931648738135, 148.70177640447136, 1.5879263182430057]
  - type: unicycle_first_order_0_sphere
    start: [38.5971310343828, 119.87087711719184, -0.9601917569909157]
    goal: [67.73704498506197, 175.67493993315497, -1.098009224460696]
  - type: unicycle_first_order_0_sphere
    start: [140.6982969735806, 153.9348140942447, -1.7780802151411508]
    goal: [202.056830578243, 196.56606050446337, 2.517380144558498]
  - type: unicycle_first_order_0_sphere
    start: [29.82266576960596, 92.80730791162733, -2.237901785456529]
    goal: [53.348732257643455, 36.15851382040268, -1.5885712700487202]
  - type: unicycle_first_order_0_sphere
    start: [139.41766375764823, 121.71334680910779, -2.9786948532462607]
    goal: [92.58832527473992, 69.9243209470888, 2.092724820444344]
  - type: unicycle_first_order_0_sphere
    start: [159.133873420689, 111.97125062627023, 0.5349483648334936]
    goal: [37.60313971374639, 142.87399832829303, -1.9176551451068382]
  - type: unicycle_first_order_0_sphere
    start: [116.60683186650391, 219.80656672235511, -0.9731557116067711]
    goal: [72.53562505932672, 146.38891910947095, -0.06814357948730398]
  - type: unicycle_first_order_0_sphere
    start: [44.77011872121757, 42.84177852935301, 2.338858315554826]
    goal: [180.23340974216342, 116.25074414393679, 1.210912314725097]
  - type: unicycle_first_order_0_sphere
    start: [204.46965913228857, 190.20760129415638, -0.6931722016569242]
    goal: [64.43869217169258, 18.639800563167498, -1.1034515814653743]
  - type: unicycle_first_order_0_sphere
    start: [112.66043564649587, 133.08646858735722, -2.0871885720112466]
    goal: [216.8687612569803, 74.40563339462811, 2.5177755770864714]
  - type: unicycle_first_order_0_sphere
    start: [168.81486105980804, 198.5826375929349, -1.766127720646885]
    goal: [45.1706245810469, 173.94418180639124, -0.8536414042322198]
  - type: unicycle_first_order_0_sphere
    start: [34.19227707040655, 139.18365091355145, 1.884152774238263]
    goal: [190.2783001630827, 5.440800160573554, 1.698617045247146]
  - type: unicycle_first_order_0_sphere
    start: [157.31946031134893, 142.6837157277551, -2.62938356629281]
    goal: [113.10500738232231, 178.1783228147707, 1.6329269482430568]
  - type: unicycle_first_order_0_sphere
    start: [37.53881840861522, 28.346693035619996, 2.0657260810768143]
    goal: [200.83506512929142, 67.71302666785601, 0.7869698143738257]
  - type: unicycle_first_order_0_sphere
    start: [216.26906079292684, 137.1976199664738, 1.8601550778924905]
    goal: [64.60056914862736, 15.048330191339529, 0.9909802937896393]
  - type: unicycle_first_order_0_sphere
    start: [69.43519221023851, 231.51377395564822, -2.0154868952214624]
    goal: [213.98059923379944, 16.748697755305773, 1.951944640792573]
  - type: unicycle_first_order_0_sphere
    start: [110.41243348032158, 145.5311407348707, -2.663617335265595]
    goal: [92.42565741728569, 30.166812997277784, -2.551073627998802]
  - type: unicycle_first_order_0_sphere
    start: [144.17499719467114, 178.28584841740542, 1.8421758741460437]
    goal: [225.36613593571346, 209.84352653558136, -1.9894026285987911]
  - type: unicycle_first_order_0_sphere
    start: [149.61693271875723, 25.718059363475046, -2.1947064014209996]
    goal: [99.47922664744398, 37.27743723895964, -0.20717432212052866]
  - type: unicycle_first_order_0_sphere
    start: [148.91865524359693, 98.67128130526802, 2.4226518797278587]
    goal: [176.06095553064523, 67.80238929371508, 0.14366554402866294]
  - type: unicycle_first_order_0_sphere
    start: [231.31287110753806, 196.90532996869985, 0.04170778373925854]
    goal: [221.74122725869444, 50.70461766529159, -0.4747017149132855]
  - type: unicycle_first_order_0_sphere
    start: [121.33405733740017, 71.27068495812601, 1.9728050186094812]
    goal: [35.42814979645624, 122.82309334436526, -0.20572506273541213]
  - type: unicycle_first_order_0_sphere
    start: [107.77865301294655, 194.47327190873833, 0.5198040509473727]
    goal: [224.19253898939, 45.42134357065907, -2.9403281772779377]
  - type: unicycle_first_order_0_sphere
    start: [115.43316327312945, 88.2420237297703, -3.077535565414384]
    goal: [191.83162157401725, 100.15946736555678, -1.715263728031009]
  - type: unicycle_first_order_0_sphere
    start: [29.92357588433568, 73.96155653213088, -1.9895029630276226]
    goal: [3.00194252561331, 162.99028343381605, 1.88403290979171]
  - type: unicycle_first_order_0_sphere
    start: [82.95189558270785, 231.45398500477097, 1.4208391295986944]
    goal: [71.40125316419031, 70.12206970485843, 0.3600759382570211]
  - type: unicycle_first_order_0_sphere
    start: [152.89137099790236, 20.136251717545708, 2.5530086503174854]
    goal: [43.61975298065686, 126.15857323554197, -2.6810718943888707]
  - type: unicycle_first_order_0_sphere
    start: [78.86750263070948, 137.4677247354129, 0.2187709577963619]
    goal: [33.77284815584354, 12.729059224387223, -2.2409971835644478]
  - type: unicycle_first_order_0_sphere
    start: [54.19804304187, 228.5437655255105, 2.9549467306884614]
    goal: [48.12675917755848, 59.51800344406771, -2.5066926518911936]
  - type: unicycle_first_order_0_sphere
    start: [77.73101739669482, 6.2701322250634535, -0.23399416729338185]
    goal: [72.86984356366182, 196.49421410240444, -1.8179621578788887]
  - type: unicycle_first_order_0_sphere
    start: [196.66268334981345, 173.55176494951496, -1.4958026846843124]
    goal: [125.8192979041271, 12.15001533828528, 3.0590941371855385]
  - type: unicycle_first_order_0_sphere
    start: [179.554786237462, 23.34006126091225, -0.28430087845824215]
    goal: [195.65496344583565, 205.7393208008611, 0.3256522039094638]
  - type: unicycle_first_order_0_sphere
    start: [114.45016918900158, 38.21123832271838, -2.3539729853929607]
    goal: [131.92706187618202, 183.25226522601218, 0.8500522352572562]
  - type: unicycle_first_order_0_sphere
    start: [148.58255178585523, 224.03160379694563, -2.28301485125346]
    goal: [138.79424125152116, 210.41995218736068, 3.1005178629199985]
  - type: unicycle_first_order_0_sphere
    start: [224.5830479334447, 57.16294500217415, 1.4773846530529573]
    goal: [48.32426560270144, 6.911849494987125, -0.8556266803171364]
  - type: unicycle_first_order_0_sphere
    start: [192.93986223741427, 148.86853055863492, -1.6716751925385498]
    goal: [104.57600870232828, 28.578079666764033, 2.1980033148904203]
  - type: unicycle_first_order_0_sphere
    start: [188.66970742900344, 86.59939778681404, -2.2508513126690044]
    goal: [95.97337381255058, 110.14389398658784, -1.6705182808200605]
  - type: unicycle_first_order_0_sphere
    start: [9.610940819458786, 87.49903765487905, -0.8038113304938892]
    goal: [207.69861586424355, 225.5011313721996, 1.3428408659902216]
  - type: unicycle_first_order_0_sphere
    start: [39.90427315511219, 157.16906635614689, -2.4308960492023997]
    goal: [184.61059614113782, 79.85784847859557, -0.5314400394479049]
  - type: unicycle_first_order_0_sphere
    start: [25.36287080884915, 204.80681368303684, -2.777062609916077]
    goal: [162.94340431490753, 35.808799384022144, 1.1977393448693494]
  - type: unicycle_first_order_0_sphere
    start: [164.86966231848845, 153.69771809355257, 2.496627518409502]
    goal: [190.2499432200354, 7.49226097026194, 0.6929923190375407]
  - type: unicycle_first_order_0_sphere
    start: [150.79528757761344, 158.13161414417647, 0.007559764771636779]
    goal: [213.81090971506472, 95.73215857922202, 0.5145689082737501]
  - type: unicycle_first_order_0_sphere
    start: [68.90713306704934, 87.38906576400147, -1.3440850387474952]
    goal: [206.11581484449167, 60.0810306099259, -1.3202384546457038]
  - type: unicycle_first_order_0_sphere
    start: [122.51254626896909, 125.37873159429155, 0.3047179263666955]
    goal: [99.90081568054835, 174.64717542517906, 0.46369874545504297]
  - type: unicycle_first_order_0_sphere
    start: [220.16177028388861, 27.755122585379226, -2.792029824605603]
    goal: [40.923872263029764, 233.0294958181646, 2.1408025309339322]
  - type: unicycle_first_order_0_sphere
    start: [167.8627440924955, 68.06001321159202, -0.6461109805919532]
    goal: [99.21607917613541, 231.0302762900488, 2.740357709405913]
  - type: unicycle_first_order_0_sphere
    start: [43.987345759714735, 54.23184370849199, 0.06731118717378193]
    goal: [159.41475370123658, 50.63888566731505, -2.4843903136124346]
  - type: unicycle_first_order_0_sphere
    start: [125.0471481800662, 12.259311412316256, 2.6991313307588003]
    goal: [50.86688576821944, 169.44008738363027, -0.14307019595982862]
  - type: unicycle_first_order_0_sphere
    start: [93.7418699829583, 10.02109947561191, 1.168588646558928]
    goal: [202.15086397452595, 217.26096157672208, -0.013234825540811457]
  - type: unicycle_first_order_0_sphere
    start: [97.96111915696878, 23.892960066031602, -3.080489410932981]
    goal: [133.18033190652457, 174.14661516480732, 1.345826081672258]
  - type: unicycle_first_order_0_sphere
    start: [139.43815252565798, 192.99757435188204, 2.2777556004853263]
    goal: [97.0280686564865, 26.74152790308787, 0.767673024596927]
  - type: unicycle_first_order_0_sphere
    start: [138.63876608242936, 39.91406583482511, 1.7730538009332522]
    goal: [19.794101661353437, 187.84759883251763, 2.384127623711861]
  - type: unicycle_first_order_0_sphere
    start: [41.2389967840787, 135.91201485734, 2.0703880006709774]
    goal: [219.45717442566698, 134.78417137537565, 0.08519508756006156]
  - type: unicycle_first_order_0_sphere
    start: [110.17616563255643, 168.4083271677881, -2.639856654048323]
    goal: [151.02119837391723, 29.527436824985767, -0.869348487116071]
  - type: unicycle_first_order_0_sphere
    start: [175.81948471384126, 166.3748913433222, 0.8591228202956982]
    goal: [191.2047456989676, 103.20450117033563, -0.0466022054056201]
  - type: unicycle_first_order_0_sphere
    start: [229.75875545970104, 177.95413329104605, -0.04311827827388903]
    goal: [150.54744312931723, 17.82426294999733, -1.100685731637352]
  - type: unicycle_first_order_0_sphere
    start: [111.52620327263168, 175.70759867086394, -1.6997452780999778]
    goal: [70.1504664142164, 138.26559455939687, -0.43493454836429324]
  - type: unicycle_first_order_0_sphere
    start: [85.21491765548303, 35.46475182055956, -1.651863322398433]
    goal: [117.18575999285954, 218.38539582188687, -2.1785483457144865]
  - type: unicycle_first_order_0_sphere
    start: [194.32919107058993, 37.032830071641044, 2.8872251143203567]
    goal: [60.2824392292753, 230.8903363836121, -0.06852313722943837]
  - type: unicycle_first_order_0_sphere
    start: [52.66156470165917, 212.03676076202294, -0.15695669589240913]
    goal: [118.115651029104, 46.420238711032646, -1.44529995005996]
  - type: unicycle_first_order_0_sphere
    start: [103.43999417694465, 219.72459920184843, 3.1401052321813623]
    goal: [59.89636234661289, 158.97450873971968, 1.508311658835404]
  - type: unicycle_first_order_0_sphere
    start: [195.1159961073686, 69.03266756588734, -1.4962166864456947]
    goal: [127.58950038601513, 162.44204263390586, 2.499195003887131]
  - type: unicycle_first_order_0_sphere
    start: [187.12005710782444, 61.3412970658717, 0.5255782479906661]
    goal: [4.624445378977183, 201.11701439911064, -2.3411286591835943]
  - type: unicycle_first_order_0_sphere
    start: [148.1109108947679, 4.090206223677375, 0.7106173253938275]
    goal: [18.248890272016535, 201.57617524254374, -2.487966780980002]
  - type: unicycle_first_order_0_sphere
    start: [167.28627170018265, 156.3237337013142, -2.8746059979014675]
    goal: [74.03729222897165, 172.79062610990644, -0.8167603151751242]
  - type: unicycle_first_order_0_sphere
    start: [104.59987261459848, 23.645382565519714, 1.229531482455994]
    goal: [99.56849503872964, 135.14304421244142, 2.4757707754823404]
  - type: unicycle_first_order_0_sphere
    start: [75.12197399241238, 7.618694856372626, 1.008622621626131]
    goal: [32.23662612192944, 57.797703397802714, 2.7202588741461042]
  - type: unicycle_first_order_0_sphere
    start: [79.62128471657432, 113.29371527424753, 3.127853720898784]
    goal: [171.14552926539943, 24.55804997184107, 0.6815454297508357]
  - type: unicycle_first_order_0_sphere
    start: [125.35845199214586, 76.76488081798736, -2.416179663386984]
    goal: [211.90517341678918, 200.43854318044183, 2.0340493199067877]
  - type: unicycle_first_order_0_sphere
    start: [136.58455344582822, 133.61714849509752, -2.298829114240167]
    goal: [23.411086987158804, 23.70352308649536, 0.36878554145183395]
  - type: unicycle_first_order_0_sphere
    start: [164.06944916394946, 10.358244087646533, 2.4415101507380417]
    goal: [178.9209383077862, 97.14917234607786, -1.638099121090337]
  - type: unicycle_first_order_0_sphere
    start: [211.8024219845708, 218.52916741944549, 1.059259603129596]
    goal: [86.31575217307645, 104.68940441048794, -2.351115335870625]
  - type: unicycle_first_order_0_sphere
    start: [110.92910460600947, 154.1500501791935, -1.971868125983203]
    goal: [211.17087987110054, 96.55193219473132, 1.3695223938758003]
  - type: unicycle_first_order_0_sphere
    start: [167.95560320614803, 129.22223926729484, -1.5882696503622071]
    goal: [196.78531188783896, 124.66277475088319, -2.7382935853804797]
  - type: unicycle_first_order_0_sphere
    start: [85.02276179713618, 216.86589063223212, 1.2756209690450682]
    goal: [167.31993230732297, 172.30652931679626, -0.32149477695326123]
  - type: unicycle_first_order_0_sphere
    start: [223.05397897424044, 43.3439603530511, -0.5943148324381182]
    goal: [178.05373582013482, 28.975567850804932, 1.818194043213543]
  - type: unicycle_first_order_0_sphere
    start: [99.75102930294385, 137.06195292852965, 1.6498959781398632]
    goal: [86.7870163427975, 163.60155283074218, 2.4494798549473433]
  - type: unicycle_first_order_0_sphere
    start: [188.52211518897033, 31.50671080529362, 0.5246518559730879]
    goal: [89.68374791107063, 63.68929940267923, 2.199425452717695]
  - type: unicycle_first_order_0_sphere
    start: [92.2454140149585, 30.945441982612977, 2.11366756077554]
    goal: [162.5817901644966, 73.37086902633625, -0.11739688246604629]
  - type: unicycle_first_order_0_sphere
    start: [44.92721017382166, 114.69409522381966, -0.27940646043598605]
    goal: [223.5605219267885, 144.5213203183045, 1.1016532914201846]
  - type: unicycle_first_order_0_sphere
    start: [164.85022870720536, 226.67330766808627, 2.795999886125519]
    goal: [154.28594668905882, 172.3540062503525, -1.9038008758028426]
  - type: unicycle_first_order_0_sphere
    start: [154.13940337637928, 105.68415663438785, -2.4606058556651393]
    goal: [7.786183919345241, 134.1344267518141, 1.5711611707374908]
  - type: unicycle_first_order_0_sphere
    start: [129.32661370534618, 218.7236814642867, 2.8961305851571275]
    goal: [123.36451558334697, 149.54300908070923, -0.9384637686481079]
  - type: unicycle_first_order_0_sphere
    start: [34.7293492008776, 143.49100978669102, -2.3721419267684722]
    goal: [143.5107730758333, 230.47888313441626, 3.0078203669730703]
  - type: unicycle_first_order_0_sphere
    start: [1.5714218662317423, 60.93932708489071, 1.4373806328383036]
    goal: [83.184975689994, 60.70113162164232, 1.6284439464043592]
  - type: unicycle_first_order_0_sphere
    start: [114.55705440611762, 186.70185806877936, 2.8457270726438173]
    goal: [178.26346364889378, 67.88188431237558, -0.3908724991551069]
  - type: unicycle_first_order_0_sphere
    start: [108.7994900407823, 191.79189400783744, 2.2772188474263215]
    goal: [186.12913516053067, 188.67623420528076, -1.7532512988720066]
  - type: unicycle_first_order_0_sphere
    start: [44.31406364113628, 103.08413255357108, 2.853004725085598]
    goal: [73.22435745494437, 194.03812060150938, -2.3816246536927337]
  - type: unicycle_first_order_0_sphere
    start: [68.28907518440188, 209.23176892631594, 3.052506546076992]
    goal: [94.07562191247149, 26.104857840409363, 0.9555436553390484]
  - type: unicycle_first_order_0_sphere
    start: [168.97150667491312, 22.248636543026834, -1.8475610169353263]
    goal: [27.14275249640922, 168.27977772935068, 0.17019456064593586]
  - type: unicycle_first_order_0_sphere
    start: [131.98368407977114, 36.164354890654316, 2.3878449927125462]
    goal: [195.24593546728704, 41.661820506448024, -1.0649181384935105]
  - type: unicycle_first_order_0_sphere
    start: [156.41734526114627, 166.27246556961288, -1.1209186444020385]
    goal: [180.2741839192594, 197.39175575806524, 0.7888409526777163]
  - type: unicycle_first_order_0_sphere
    start: [76.97172222037447, 162.24817845819814, -0.642286883763417]
    goal: [167.14259030285822, 139.68517141807644, 1.3919208021699863]
  - type: unicycle_first_order_0_sphere
    start: [16.66318043622632, 24.911486896169503, -2.1108425603550627]
    goal: [32.810975407314, 194.3663529022255, 2.682959433311966]
  - type: unicycle_first_order_0_sphere
    start: [120.91012929078178, 162.80125991184696, 2.3396120720421703]
    goal: [142.31899457196434, 92.31707016333947, -0.5800611805756852]
  - type: unicycle_first_order_0_sphere
    start: [45.70937365325437, 26.92145187973945, -1.3405053185012281]
    goal: [112.8394650695766, 176.87277975190898, -0.5908577506729715]
  - type: unicycle_first_order_0_sphere
    start: [70.94206633695192, 174.14606756385214, 1.8337173773888216]
    goal: [6.750572518421515, 163.42536812000085, -0.8582093620830777]
  - type: unicycle_first_order_0_sphere
    start: [104.14378130151665, 155.72535924080708, -1.9737759921500793]
    goal: [167.75530715238804, 143.94458239108013, -2.6574218863643435]
  - type: unicycle_first_order_0_sphere
    start: [46.61521563251976, 82.3886813503733, 0.29639470271578583]
    goal: [229.76629268541578, 69.62420290479758, -2.917309092253111]
  - type: unicycle_first_order_0_sphere
    start: [13.860950484310521, 54.93151791804082, -1.3700554412541983]
    goal: [49.91833929910095, 156.1976165131712, 1.279474452017836]
  - type: unicycle_first_order_0_sphere
    start: [167.1762830415344, 208.72427735363217, 2.0317480467782225]
    goal: [88.83206179042091, 36.74970043614642, -2.4909046310519756]
  - type: unicycle_first_order_0_sphere
    start: [178.97071179868738, 111.64514642843851, 0.5013124031961449]
    goal: [153.02807153545209, 204.76846099735886, -1.49654141432241]
  - type: unicycle_first_order_0_sphere
    start: [141.45765483015342, 113.83070716684395, -1.1442778389301789]
    goal: [89.32518242205745, 175.64780316828717, 1.7532871789765334]
  - type: unicycle_first_order_0_sphere
    start: [23.576756170659525, 174.08310666971732, -1.5832413789617594]
    goal: [85.5535872156436, 187.1353069034074, -0.009094547565082323]
  - type: unicycle_first_order_0_sphere
    start: [161.4976518097208, 1.1043142698846482, 1.7392512788182088]
    goal: [87.85557970111564, 198.06329417279258, -2.33668497151235]
  - type: unicycle_first_order_0_sphere
    start: [215.27408836199234, 76.39473712012607, 1.7992964262445676]
    goal: [165.28534359617737, 183.76749131050428, 1.2329115329472993]
  - type: unicycle_first_order_0_sphere
    start: [9.751037088414133, 142.46637390273585, 2.8232067384723054]
    goal: [15.84934749539972, 127.76947749607875, -0.7960736717751646]
  - type: unicycle_first_order_0_sphere
    start: [174.9210202734658, 58.38920918256876, -2.973537473990626]
    goal: [71.09339357393984, 159.22742698560737, -1.1588853883589239]
  - type: unicycle_first_order_0_sphere
    start: [35.634245018609526, 168.0227807346485, 1.9051452930238266]
    goal: [74.35347109338583, 137.50904808650742, 2.9175651632383977]
  - type: unicycle_first_order_0_sphere
    start: [141.6181726690084, 158.7130558681734, -0.876456555128422]
    goal: [7.875705231093802, 91.74014500727628, 1.9154677366217419]
  - type: unicycle_first_order_0_sphere
    start: [170.65732955228518, 69.29752444507083, -2.3102649692951793]
    goal: [45.116686750487546, 112.13418807343326, 1.1682819863354874]
  - type: unicycle_first_order_0_sphere
    start: [159.76698806155235, 92.2903403883152, 0.7593554683406234]
    goal: [48.78074266293165, 212.52823382519048, -1.0000251791518262]
  - type: unicycle_first_order_0_sphere
    start: [116.14372940937616, 184.8340608579308, -2.3588125459183993]
    goal: [194.9911929106428, 65.16247475267068, 1.1888693200376794]
  - type: unicycle_first_order_0_sphere
    start: [24.55810791550675, 198.69943714267112, 1.0344176496369402]
    goal: [148.72754319827683, 124.82570762299117, -0.07317244074995699]
  - type: unicycle_first_order_0_sphere
    start: [147.24959807597307, 12.157429818344397, -2.4052568744430545]
    goal: [11.927750215982401, 203.52967735412255, -2.343565599528769]
  - type: unicycle_first_order_0_sphere
    start: [188.90645377014476, 169.98340183119288, 0.835722778233984]
    goal: [185.93842118255787, 58.241760778200344, 1.4009339667526248]
  - type: unicycle_first_order_0_sphere
    start: [158.92609161291546, 137.58756190976828, -2.6052509225892413]
    goal: [108.0736868613479, 212.2432755648755, 2.5169604885573866]
  - type: unicycle_first_order_0_sphere
    start: [180.48846556380076, 202.5390984789862, -1.0263171130308995]
    goal: [175.05865451349035, 132.6429220472305, -0.7173602639159085]
  - type: unicycle_first_order_0_sphere
    start: [144.3252967359009, 21.75016892000942, 1.1506359528319932]
    goal: [127.55371350530491, 174.77267957131642, 1.4317661408843785]
  - type: unicycle_first_order_0_sphere
    start: [47.86627845504491, 150.0393991183309, -0.7946613599692776]
    goal: [31.072906328972287, 170.69537637263355, 0.2954978621219855]
  - type: unicycle_first_order_0_sphere
    start: [230.96095772871698, 24.069038288066224, 3.0549631758453684]
    goal: [114.0532093228694, 222.2298983807925, -1.292838060899273]
  - type: unicycle_first_order_0_sphere
    start: [112.90158568108272, 192.14785238450654, -1.2322995641897878]
    goal: [22.170596990254513, 220.5591415368539, 0.46275456983042496]
  - type: unicycle_first_order_0_sphere
    start: [60.636478943791175, 229.59302326361714, 2.4691061186180114]
    goal: [94.82520875140682, 227.8837566366605, 0.7184443768660906]
  - type: unicycle_first_order_0_sphere
    start: [30.030577030506638, 171.99618871115484, 0.5095694580189942]
    goal: [71.10010395394337, 110.85288780119929, 1.565825816953871]
  - type: unicycle_first_order_0_sphere
    start: [89.24578016540787, 84.4853712176666, 1.2462604529497145]
    goal: [68.59338546261017, 26.621882129491958, 2.5593958916285233]
  - type: unicycle_first_order_0_sphere
    start: [19.141944154908895, 26.897076122783364, 1.3604758890238484]
    goal: [180.2646534494121, 79.34022684882659, 1.0038058300205357]
  - type: unicycle_first_order_0_sphere
    start: [14.06042549443648, 45.556595293686485, -2.4827699176197275]
    goal: [148.69186944917934, 148.29698900566856, -1.7279065309181556]
  - type: unicycle_first_order_0_sphere
    start: [118.89687079539004, 224.41787913048537, 1.3320665898822384]
    goal: [10.339937716896719, 69.73087441467219, 1.1744137271930128]
  - type: unicycle_first_order_0_sphere
    start: [80.87178863119864, 163.66344053219535, 1.7446651289092587]
    goal: [10.039322883596286, 80.03510076031189, 0.3748864909601899]
  - type: unicycle_first_order_0_sphere
    start: [208.75093088890844, 151.8075320412384, -0.8273229077191662]
    goal: [119.02775358269339, 113.06864653941857, -2.9232187522359268]
  - type: unicycle_first_order_0_sphere
    start: [146.19530961705726, 200.35177162358585, -0.5549583696725495]
    goal: [92.31890490209594, 167.7979252617797, -1.2467892844599104]
  - type: unicycle_first_order_0_sphere
    start: [167.70103146619687, 104.74323846373107, -2.345336227374046]
    goal: [79.5615625692138, 147.24462786194766, 2.1631910744946703]
  - type: unicycle_first_order_0_sphere
    start: [228.9355354766491, 75.56535234067472, -0.18367816241873314]
    goal: [36.41134362829242, 229.2646614930153, 0.9570794136618002]
  - type: unicycle_first_order_0_sphere
    start: [152.07856277896943, 110.47022931707663, 0.9186143976236227]
    goal: [127.68044869318955, 153.90346007144197, 1.4577830363254893]
  - type: unicycle_first_order_0_sphere
    start: [50.61578322787425, 162.23375265362057, 0.6339523021951141]
    goal: [126.26885609339345, 219.67178218808652, 1.0008179424181147]
  - type: unicycle_first_order_0_sphere
    start: [153.32455336954953, 8.114266972258296, 2.473212114704916]
    goal: [55.172807912714084, 186.41042683634925, 2.3785555749439338]
  - type: unicycle_first_order_0_sphere
    start: [226.9334427413421, 184.23679831970375, 0.5804128169944263]
    goal: [38.22694187479703, 221.21738610756674, 2.167811098622721]
  - type: unicycle_first_order_0_sphere
    start: [108.53677675255757, 12.268413190594279, -1.4092034862350826]
    goal: [76.33543185066438, 71.25497761939785, 0.29349288916434046]
  - type: unicycle_first_order_0_sphere
    start: [44.276215275310896, 38.38474223005932, 1.2617326421870656]
    goal: [168.1451629969796, 114.24684286714101, -2.9867992759009625]
  - type: unicycle_first_order_0_sphere
    start: [62.3273656523028, 65.79758311444385, 0.4416456492059484]
    goal: [79.66614214753744, 64.627254479814, 2.6630717445101784]
  - type: unicycle_first_order_0_sphere
    start: [162.38801971057575, 77.89107540411429, -1.8190339503985264]
    goal: [114.79468260693112, 110.090322243233, 1.876015573284631]
  - type: unicycle_first_order_0_sphere
    start: [60.13281914945985, 122.89488191698712, 0.5611837436934386]
    goal: [44.77731538058512, 135.70757670688477, 2.5814996938643686]
  - type: unicycle_first_order_0_sphere
    start: [187.30730052362185, 173.4858228473513, 2.0142987939819603]
    goal: [177.57184984784135, 184.12969732743474, -1.7356692580901831]
  - type: unicycle_first_order_0_sphere
    start: [201.41970328796748, 82.51113870570295, 1.8818603088814232]
    goal: [200.16621304129814, 40.505321507664085, 1.8812366994366547]
  - type: unicycle_first_order_0_sphere
    start: [92.70944370459935, 21.364499138358365, 0.3436937277770933]
    goal: [57.57463317878135, 41.503699135143506, -1.8349837913808422]
  - type: unicycle_first_order_0_sphere
    start: [215.19868821542906, 102.9099216565715, -0.21561071900823903]
    goal: [102.22255174830885, 63.04325007219865, -0.8517135093362773]
  - type: unicycle_first_order_0_sphere
    start: [7.468310146852375, 91.13690067854179, 0.7433894634595815]
    goal: [112.72866642796511, 54.93975575918913, -0.5486289530864492]
  - type: unicycle_first_order_0_sphere
    start: [11.381731934776191, 40.17027119604233, 1.8181485069178702]
    goal: [167.7221055507615, 50.127208682333766, 2.2484286935139046]
  - type: unicycle_first_order_0_sphere
    start: [189.8207408404511, 146.28017830181568, -3.0598560366647494]
    goal: [180.095870997758, 167.70671250363898, -2.8293144769936935]
  - type: unicycle_first_order_0_sphere
    start: [81.5080311282264, 113.18817636768706, -0.8553508517872359]
    goal: [201.52283260094657, 83.95304962672456, 1.1276616922671518]
  - type: unicycle_first_order_0_sphere
    start: [168.75804592678332, 158.95809146701316, 2.795889309362491]
    goal: [214.33142832780334, 83.17752336590122, -1.8231554053627175]
  - type: unicycle_first_order_0_sphere
    start: [129.25502270931517, 100.77521058042898, -2.939753301298865]
    goal: [189.30776445585317, 93.38263351112974, 1.3536093309869877]
  - type: unicycle_first_order_0_sphere
    start: [204.83027095704043, 138.7757855904052, -2.661984531462777]
    goal: [114.05826480897218, 214.06158822308788, 1.4239092912311087]
  - type: unicycle_first_order_0_sphere
    start: [126.08528797320679, 14.174270659156297, -2.4205437492379493]
    goal: [70.69661854537581, 32.371929311247875, -1.6080089379928]
  - type: unicycle_first_order_0_sphere
    start: [50.41404350338105, 81.3038788470499, -0.41346918394074494]
    goal: [213.3499083840402, 77.56353701941059, -0.6151295726594319]
  - type: unicycle_first_order_0_sphere
    start: [127.67699802835084, 15.348125347285997, -1.5745340967881754]
    goal: [49.48385043570509, 169.19378026871013, 2.808649372407718]
  - type: unicycle_first_order_0_sphere
    start: [108.79501521376837, 208.540968977855, 2.4429893127934568]
    goal: [169.91850576925688, 22.54033778517767, 2.2292043052714767]
  - type: unicycle_first_order_0_sphere
    start: [97.24443225495322, 16.603669854356916, -2.362230294448283]
    goal: [198.71028667880984, 193.8525118233239, 0.3192213777643178]
  - type: unicycle_first_order_0_sphere
    start: [99.21137889663571, 57.46253484004702, 0.11967614467200294]
    goal: [185.02699463284756, 66.98341753872818, -0.07172736797994084]
  - type: unicycle_first_order_0_sphere
    start: [29.915964136348435, 182.7210938264615, -2.4606212593146495]
    goal: [13.018394411967606, 91.84042613518004, 0.8532213028222753]
  - type: unicycle_first_order_0_sphere
    start: [187.93568768300867, 102.04127879200182, 1.0556090997995344]
    goal: [74.15542544096692, 128.1100788717286, -2.2539935528183266]
  - type: unicycle_first_order_0_sphere
    start: [223.86300468055043, 175.48848598507746, 0.5520519213261812]
    goal: [73.92604475825944, 53.517333249620826, 0.29890122825133103]
  - type: unicycle_first_order_0_sphere
    start: [51.17667681131099, 140.4282336171342, -2.263395241423101]
    goal: [157.0056979787397, 112.74167348277027, 0.12256386749472714]
  - type: unicycle_first_order_0_sphere
    start: [171.98591789308142, 227.11336302115023, 1.365852566219143]
    goal: [121.47216348767483, 92.04983308419234, 0.6154902780710718]
  - type: unicycle_first_order_0_sphere
    start: [103.38808268452127, 135.4798952321001, 1.3782251761885647]
    goal: [146.53128242610182, 186.04698360529915, 2.1304874578088038]
  - type: unicycle_first_order_0_sphere
    start: [158.27294116068398, 2.56537265780406, -0.8284281431418679]
    goal: [22.397518803701434, 115.21408816870763, -0.8608440124659982]
  - type: unicycle_first_order_0_sphere
    start: [228.18610142322217, 69.65871926660448, -0.11559319568231397]
    goal: [89.23587906413024, 28.23294873857202, 1.6855030950924528]
  - type: unicycle_first_order_0_sphere
    start: [183.9760899216669, 228.26661958725074, -2.4323760006304145]
    goal: [19.905325299041355, 204.86175856913715, -3.1285621293834653]
  - type: unicycle_first_order_0_sphere
    start: [165.8428649025863, 229.50336237209297, 2.623534118823385]
    goal: [202.18354479948692, 114.03062856815964, 0.103039317422013]
  - type: unicycle_first_order_0_sphere
    start: [140.23643023278956, 69.76437783911474, -1.2234726237203295]
    goal: [58.818768872830155, 145.85931841277096, 1.0505259416341506]
  - type: unicycle_first_order_0_sphere
    start: [73.81635205050189, 159.55701346015437, 1.3873787471239973]
    goal: [207.26534388192022, 136.20453705422216, 1.8358969656250368]
  - type: unicycle_first_order_0_sphere
    start: [205.66807529510217, 120.532768069028, -3.137167840240005]
    goal: [97.30123011838907, 159.09608684329083, -0.6325158939751332]
  - type: unicycle_first_order_0_sphere
    start: [68.53605984072145, 199.99335328019035, 0.6541962249560043]
    goal: [161.27530392170902, 130.4653131409571, 0.9196160744655533]
  - type: unicycle_first_order_0_sphere
    start: [139.68606175466445, 191.75078411371976, -2.645983773217979]
    goal: [135.43578677709877, 48.13246496282204, 2.676264309184438]
  - type: unicycle_first_order_0_sphere
    start: [153.6583227469006, 162.90689662041515, -0.11926898277676523]
    goal: [160.04536237191488, 208.27008161313447, -2.224426462127517]
  - type: unicycle_first_order_0_sphere
    start: [128.23040182731722, 188.58062508216304, 2.641921310571223]
    goal: [222.82009356037497, 66.58698814716787, 2.8178983411889655]
  - type: unicycle_first_order_0_sphere
    start: [109.99517410560674, 43.49166688479809, -2.1089744942872697]
    goal: [220.28629778500894, 191.01035778025047, -0.4654085001152919]
  - type: unicycle_first_order_0_sphere
    start: [30.17205962734052, 152.67234857877264, 2.1780967616665956]
    goal: [23.518265088746443, 99.31633789043073, -2.7783410395710084]
  - type: unicycle_first_order_0_sphere
    start: [5.204490738090103, 88.25938999947961, 0.7656267161086467]
    goal: [34.90568019942907, 157.68948810003107, -1.0245123670530125]
  - type: unicycle_first_order_0_sphere
    start: [140.66271899956004, 139.99783377819443, 1.2834764602922144]
    goal: [143.62363159963198, 54.16507302126296, -3.0544031864708248]
  - type: unicycle_first_order_0_sphere
    start: [210.93792720333664, 223.88434183366516, -0.9036319440852858]
    goal: [54.48053918368561, 163.25180083978023, 1.6642114729197663]
  - type: unicycle_first_order_0_sphere
    start: [57.54188590625821, 222.08431964069615, -2.647839280576448]
    goal: [130.55281756887072, 101.97216178457172, 1.4588666173611617]
  - type: unicycle_first_order_0_sphere
    start: [164.50222915046848, 183.69576499864132, -1.280558600353816]
    goal: [76.33688743329375, 146.8030466069878, -2.48441685362406]
  - type: unicycle_first_order_0_sphere
    start: [16.390139760685653, 160.77435328356174, -2.419291760017595]
    goal: [41.64464169981704, 80.77992829637256, 1.5146200058501185]
  - type: unicycle_first_order_0_sphere
    start: [148.99624890510083, 139.48050454437637, 1.8575519139618377]
    goal: [124.94960167633504, 33.478762407680364, 0.1715016722003453]
  - type: unicycle_first_order_0_sphere
    start: [125.76334844498889, 8.978117334863953, -0.6725079639992648]
    goal: [67.01020569205456, 127.1473769662004, -0.07978747797079544]
  - type: unicycle_first_order_0_sphere
    start: [183.31447108878754, 18.686834682612766, -0.9432625782968649]
    goal: [45.19505354964142, 123.26914226468999, -0.06439415903717682]
  - type: unicycle_first_order_0_sphere
    start: [180.45122095417216, 121.94189095625134, -0.13953040308966047]
    goal: [184.2184191444761, 29.556857848744475, -0.7581574345783815]
  - type: unicycle_first_order_0_sphere
    start: [52.06575359612437, 80.46963081554745, -2.657386729001532]
    goal: [20.91130602163164, 200.93998861322635, 2.8151718330554694]
  - type: unicycle_first_order_0_sphere
    start: [173.74327517631707, 166.8469602218305, -2.931926834183704]
    goal: [84.09528331577985, 170.09021153167564, 1.5224192620354584]
  - type: unicycle_first_order_0_sphere
    start: [26.457420200538454, 70.6836070056937, 2.448183656496873]
    goal: [22.165188217798647, 24.745412384992253, 1.456652014387096]
  - type: unicycle_first_order_0_sphere
    start: [70.37524553010792, 203.93496520365355, -0.07422681485369553]
    goal: [90.35508537477388, 93.87090667120214, 2.4070550334287297]
  - type: unicycle_first_order_0_sphere
    start: [84.28464714202073, 221.70299033759187, 0.6131395292643411]
    goal: [105.5089985165445, 66.77762799637642, 2.5534715181080765]
  - type: unicycle_first_order_0_sphere
    start: [158.40516759977845, 76.84581122737055, -0.3654691941555641]
    goal: [88.41869992129458, 62.10691579468659, -0.5699820422126036]
  - type: unicycle_first_order_0_sphere
    start: [88.31377713614712, 98.3900622200124, -2.306837462568485]
    goal: [64.4992194038978, 183.5616527096878, 2.3538223303204804]
  - type: unicycle_first_order_0_sphere
    start: [179.92858683220973, 164.2475530469508, -0.29267737085996837]
    goal: [176.9639991150196, 51.50383846404782, -2.4890319532442877]
  - type: unicycle_first_order_0_sphere
    start: [223.40605847003638, 104.84237393418026, -2.5251252448387]
    goal: [102.54718990510494, 93.77023725089576, -0.9591934947546688]
  - type: unicycle_first_order_0_sphere
    start: [50.32331329512315, 171.38619960316996, -1.972090876962464]
    goal: [68.33340474335222, 199.75349127534562, -1.90166751559228]
  - type: unicycle_first_order_0_sphere
    start: [196.2921689427852, 30.20477517716566, -0.47951359966581375]
    goal: [11.644867501059277, 146.43985479948844, -1.0971042482535647]
  - type: unicycle_first_order_0_sphere
    start: [163.897447383176, 26.516344065779556, -0.15958587870356844]
    goal: [141.1089120245384, 17.878958030933912, 0.9471223406321094]
  - type: unicycle_first_order_0_sphere
    start: [195.0477611065098, 94.30670318178767, 1.8896373616721265]
    goal: [7.486043531668203, 172.52712032330896, -1.836585392793877]
  - type: unicycle_first_order_0_sphere
    start: [216.4570293863784, 188.66147400180216, -0.9192623720029744]
    goal: [25.557331679063633, 29.361130716510598, 3.0217627090802077]
  - type: unicycle_first_order_0_sphere
    start: [169.8115864420282, 71.35699345752329, 1.7361134189594774]
    goal: [199.01791892590956, 137.20256690323907, 1.2725419500947739]
  - type: unicycle_first_order_0_sphere
    start: [105.62134179713274, 26.91732776726702, -2.72268485756092]
    goal: [148.88885277365918, 200.0317520874721, -0.005666224873521752]
  - type: unicycle_first_order_0_sphere
    start: [26.988815730066737, 9.155697235804478, -2.115479527083833]
    goal: [165.4055808243489, 224.62400792380694, 1.7955520340628839]
  - type: unicycle_first_order_0_sphere
    start: [74.16445148768464, 104.4171207750241, -3.0813256305397]
    goal: [125.31277589719265, 218.56823579214046, 0.40995671315607485]
  - type: unicycle_first_order_0_sphere
    start: [156.86559653679865, 188.29940416959786, -0.7709757616918487]
    goal: [115.07231691604356, 149.31667337194816, -2.667098899646268]
  - type: unicycle_first_order_0_sphere
    start: [55.215098837763094, 170.86635665111942, 0.30721679220165266]
    goal: [187.1044114971496, 231.73346351344534, 2.040826266900523]
  - type: unicycle_first_order_0_sphere
    start: [67.92807623169627, 109.38229627631334, -0.32855598420060383]
    goal: [157.7350555154756, 147.8039819886735, -2.9910210087323232]
  - type: unicycle_first_order_0_sphere
    start: [190.79553882570724, 45.36442386857643, -2.349863376301342]
    goal: [100.24288417597764, 66.64150530851022, 2.7922047492549282]
  - type: unicycle_first_order_0_sphere
    start: [92.30930729605294, 131.4267670759947, -0.11850562037741819]
    goal: [160.61290496428757, 133.9450510693918, 1.659729957432888]
  - type: unicycle_first_order_0_sphere
    start: [160.2316255444429, 30.7341356086062, 2.7252658960561984]
    goal: [154.54409782994168, 230.2106451098213, 1.436345651979761]
  - type: unicycle_first_order_0_sphere
    start: [119.1324066131538, 68.53956757020012, -0.7063125664186587]
    goal: [103.91829456037, 179.8779727529621, 0.5261578433807244]
  - type: unicycle_first_order_0_sphere
    start: [144.28464076959082, 155.30705995251427, -0.6037918684788304]
    goal: [119.18059629683698, 166.92545184781065, 1.316433394868013]
  - type: unicycle_first_order_0_sphere
    start: [142.9655813496426, 87.83077144635195, 2.3978100567368985]
    goal: [92.67502547156876, 208.8785666842136, 2.9828970597425]
  - type: unicycle_first_order_0_sphere
    start: [217.17418271530335, 123.45920271615974, -1.4895331643732026]
    goal: [145.84210221279855, 135.7095678547947, -0.04325396200473053]
  - type: unicycle_first_order_0_sphere
    start: [149.5035118205949, 107.02159415749294, -3.09226582751939]
    goal: [47.19129366021144, 61.389046176794174, -1.386441655069259]
  - type: unicycle_first_order_0_sphere
    start: [184.4284057077021, 166.1149779767521, -1.5455366031702766]
    goal: [17.322063839990978, 62.846408301504866, -1.9831541321041255]
  - type: unicycle_first_order_0_sphere
    start: [128.98332895848876, 217.75092900035585, -0.7010653845050143]
    goal: [127.1150808089218, 231.512768094938, 1.8954116230965505]
  - type: unicycle_first_order_0_sphere
    start: [151.4095062476958, 64.13929044287879, 1.396747583926727]
    goal: [44.00254393063533, 129.2353543559723, -1.5492001196541094]
  - type: unicycle_first_order_0_sphere
    start: [187.8101092907939, 25.909522367021065, -2.7756716881121615]
    goal: [84.55905708419947, 58.94470544107889, -2.3999121337728617]
  - type: unicycle_first_order_0_sphere
    start: [125.01743907696755, 75.85650102441252, -1.9992450099112888]
    goal: [204.8758291819602, 70.8117967792241, -1.606548499737811]
  - type: unicycle_first_order_0_sphere
    start: [44.870121199958135, 187.62078014160815, -2.6057898474611214]
    goal: [72.797160877711, 64.37141415355593, -0.7223327586204142]
  - type: unicycle_first_order_0_sphere
    start: [68.11607570538818, 72.65681291704165, -3.1341647203426493]
    goal: [53.691875887249296, 82.90428824105736, -0.7885731882060667]
  - type: unicycle_first_order_0_sphere
    start: [133.99527607820278, 199.21254323958448, -2.4335725885108808]
    goal: [10.087298365142537, 75.2694660007582, -0.044254571135388776]
  - type: unicycle_first_order_0_sphere
    start: [86.19721223732549, 19.723189113550276, -0.08552440402675776]
    goal: [33.08910352935206, 30.343274057627784, -2.885907166047252]
  - type: unicycle_first_order_0_sphere
    start: [67.36428965859433, 57.80386523001405, -0.926359342521538]
    goal: [210.83343995552704, 124.9092251901996, 0.03905135634146051]
  - type: unicycle_first_order_0_sphere
    start: [60.62181948272587, 176.1198935346043, 3.1111936668972273]
    goal: [73.64984185424817, 204.61144626273148, -0.17897628049170278]
  - type: unicycle_first_order_0_sphere
    start: [95.66639023913379, 213.8811787006733, 0.49045561668086224]
    goal: [159.08529156470004, 70.23310542958215, -0.30986467626123293]
  - type: unicycle_first_order_0_sphere
    start: [79.66960840525522, 189.25010800443778, 1.2440702363641956]
    goal: [76.03550228144992, 108.85350140287888, -1.374656379024658]
  - type: unicycle_first_order_0_sphere
    start: [129.57883473978148, 152.75897050244117, -0.4848817253290343]
    goal: [204.5780104020995, 28.129373372604945, 0.21051557741503624]
  - type: unicycle_first_order_0_sphere
    start: [183.5413639547504, 58.45394290859374, -2.9685241298017235]
    goal: [79.93911522448465, 30.25274869218606, 2.0307596317193832]
  - type: unicycle_first_order_0_sphere
    start: [16.10514119367383, 205.01944232180094, -0.24154991450763408]
    goal: [22.235898063960118, 229.80020652141127, -0.911789117378]
  - type: unicycle_first_order_0_sphere
    start: [194.0262829975944, 147.95899392030898, -0.5265339790200128]
    goal: [93.06941219402415, 111.69280325352106, -2.016682031097484]
  - type: unicycle_first_order_0_sphere
    start: [190.146275365635, 172.2002186228933, 1.9994200504625121]
    goal: [43.21172218894284, 35.324673248458495, -2.0152309669031707]
  - type: unicycle_first_order_0_sphere
    start: [66.35647102732226, 228.54802398711243, 0.7332619973102705]
    goal: [103.74969108750562, 17.73686228534799, -0.8383456663915219]
  - type: unicycle_first_order_0_sphere
    start: [229.47209588051982, 31.303455402242395, 1.1926629538888553]
    goal: [99.54094517187231, 19.23739903859339, -2.2342101851498932]
  - type: unicycle_first_order_0_sphere
    start: [175.3089603629314, 154.07719023666718, -2.1651950702445966]
    goal: [56.922554229512286, 137.57898953394513, 2.605923476176665]
  - type: unicycle_first_order_0_sphere
    start: [100.23927811504736, 56.92459791289228, 1.5525161276419492]
    goal: [216.35244645108943, 227.47377729497947, 0.14763216600625384]
  - type: unicycle_first_order_0_sphere
    start: [133.5183897764632, 45.76713677378814, -2.171761004051253]
    goal: [201.07239881013646, 21.846479204328425, 1.9500505717139278]
  - type: unicycle_first_order_0_sphere
    start: [184.6461966254976, 204.73291422458175, 2.4609872964646344]
    goal: [83.99580874058687, 45.987279747425085, 1.2035933622374282]
  - type: unicycle_first_order_0_sphere
    start: [171.72592047004966, 18.75780253430994, 2.157660937710986]
    goal: [157.90188846292668, 152.88878613533882, -0.0018538047972982419]
  - type: unicycle_first_order_0_sphere
    start: [113.29618560310992, 58.63475609199243, -1.448259770832085]
    goal: [36.07110930556328, 69.81057760541805, 2.1927403990894936]
  - type: unicycle_first_order_0_sphere
    start: [75.05920934974009, 38.7884207230392, -1.1454226923339095]
    goal: [183.18441405773765, 55.14367978645219, 2.9890432642160274]
  - type: unicycle_first_order_0_sphere
    start: [169.18715055038945, 47.68247341792439, 0.23053359010650443]
    goal: [174.22044150530033, 186.58376364417802, -1.8230163563040354]
  - type: unicycle_first_order_0_sphere
    start: [184.5690748051198, 112.54955219384789, -2.9065983393736143]
    goal: [124.17829941729211, 161.01381871710862, 0.4190122022867442]
  - type: unicycle_first_order_0_sphere
    start: [197.796759656336, 53.468888908570975, 1.0959271543999618]
    goal: [74.22398517374687, 119.75086872734197, -0.8190942312327825]
  - type: unicycle_first_order_0_sphere
    start: [3.704378418792734, 134.71749280293034, -0.684435710070495]
    goal: [212.46792888776983, 58.02116298076285, 1.0408221873307255]
  - type: unicycle_first_order_0_sphere
    start: [201.52782854265843, 34.00027334080848, 0.718089910117206]
    goal: [64.55495271963278, 185.81352697791078, 1.8785290381752962]
  - type: unicycle_first_order_0_sphere
    start: [70.83627106434771, 205.26731232078143, 2.91908829047917]
    goal: [120.35045766330076, 6.895331798255757, -2.7962222443009646]
  - type: unicycle_first_order_0_sphere
    start: [157.15268802241158, 37.60855234917692, 1.514516785927337]
    goal: [109.51725550684058, 211.4383221596487, -0.8420735204822964]
  - type: unicycle_first_order_0_sphere
    start: [142.24813130725806, 50.872741249523955, 0.21324467557201654]
    goal: [201.00454122530522, 193.60562390117286, -0.26614753665894986]
  - type: unicycle_first_order_0_sphere
    start: [21.390768824269117, 170.05570319622362, -1.216425773742718]
    goal: [230.83996883660285, 216.65484253517687, -2.1620572222354713]
  - type: unicycle_first_order_0_sphere
    start: [116.92393443717351, 205.54509872906326, -3.136715740051835]
    goal: [205.81225455915728, 169.23192473181538, 0.15239191536690955]
  - type: unicycle_first_order_0_sphere
    start: [27.09340671645432, 118.14683473516209, 2.869300320003817]
    goal: [52.465042712218526, 230.2951312282782, -2.7139525756890848]
  - type: unicycle_first_order_0_sphere
    start: [173.05478727877127, 6.510971301547018, -1.4319991164457857]
    goal: [222.82947486951124, 175.4284615853432, 0.2064990464420351]
  - type: unicycle_first_order_0_sphere
    start: [209.1645367287118, 37.59884459827065, 3.002724146088422]
    goal: [183.52012351405756, 158.61260712696964, -0.4158233344120168]
  - type: unicycle_first_order_0_sphere
    start: [70.56333258885626, 198.35522319662465, 2.3190300603103617]
    goal: [75.44577219567995, 223.65622589846, 0.5209034903352339]
  - type: unicycle_first_order_0_sphere
    start: [147.78007958140165, 155.59249342826337, -1.8665854698390505]
    goal: [177.47424870449822, 167.17420322486763, -1.0731139861620873]
  - type: unicycle_first_order_0_sphere
    start: [157.1292776613763, 161.67831284701268, -0.6919099605478052]
    goal: [216.0615404731233, 186.84120457406257, 0.4991406757825203]
  - type: unicycle_first_order_0_sphere
    start: [150.77341872459462, 0.6317515177850374, -2.339480306014348]
    goal: [210.01360142239997, 58.160463956097864, 2.3080434156689185]
  - type: unicycle_first_order_0_sphere
    start: [91.08431505978348, 32.37152925064054, 0.8937331509070487]
    goal: [155.04992605190722, 212.67622451823232, -1.3995689969257332]
  - type: unicycle_first_order_0_sphere
    start: [5.893990959542041, 102.10051496338929, -1.0787137375684583]
    goal: [212.9835146833966, 104.83612117738133, 2.884786022461471]
  - type: unicycle_first_order_0_sphere
    start: [126.192840653891, 80.60586912713792, 0.6153435905918081]
    goal: [143.83191653724646, 211.6086495406289, -0.3207024366488751]
  - type: unicycle_first_order_0_sphere
    start: [99.93357367523305, 224.2798963159059, -0.6287950031927809]
    goal: [150.7968621278092, 162.70486599307472, 2.06219744181859]
  - type: unicycle_first_order_0_sphere
    start: [226.2006937400158, 65.69852123728342, 1.878864729571867]
    goal: [165.6610121184781, 103.96487164573837, 2.8204786479256283]
  - type: unicycle_first_order_0_sphere
    start: [210.15836188344377, 34.66010590641717, 0.33089512711867775]
    goal: [193.826783366495, 21.86859749017392, -0.38176980857489795]
  - type: unicycle_first_order_0_sphere
    start: [217.86914206000355, 185.95109898853673, 2.6766772077106706]
    goal: [50.412773733621336, 75.9221429331154, 0.8555475615537418]
  - type: unicycle_first_order_0_sphere
    start: [217.7594768081622, 45.747169360565195, -2.9438721355256807]
    goal: [159.90816043746327, 193.4462888877473, -0.6940309871411348]
  - type: unicycle_first_order_0_sphere
    start: [213.2935455655967, 39.37433074224096, 0.7090982748220855]
    goal: [83.39374179522424, 73.55954070576493, -1.8280541452367567]
  - type: unicycle_first_order_0_sphere
    start: [86.44636421254528, 68.74649237016773, 2.8830615446387027]
    goal: [229.81389192606557, 115.28718100817242, 1.5341252830684775]
  - type: unicycle_first_order_0_sphere
    start: [217.95785162377177, 78.51863920991254, -1.010084170315781]
    goal: [198.3999115635152, 15.879931462346994, 0.12082090572864645]
  - type: unicycle_first_order_0_sphere
    start: [106.3183122587015, 89.97173156060538, 0.4773234854817252]
    goal: [226.30716750209675, 127.08489730428627, -0.9122693001108315]
  - type: unicycle_first_order_0_sphere
    start: [113.26603900054005, 37.04813743978275, 0.2256142426082519]
    goal: [172.74723094229827, 211.53130620069115, -2.5465061880625477]
  - type: unicycle_first_order_0_sphere
    start: [180.57959476884068, 215.64583166059296, -1.6222637748339301]
    goal: [139.8292803868451, 100.506441099506, 2.0395414179119253]
  - type: unicycle_first_order_0_sphere
    start: [193.49586006246716, 132.71521337090365, 3.001325393450262]
    goal: [105.98124047846309, 102.44512592441895, -0.2405245160657703]
  - type: unicycle_first_order_0_sphere
    start: [181.8781820730915, 51.76845824941718, 0.29014470490112076]
    goal: [193.89156322728635, 58.183257410808615, 1.7676269978452757]
  - type: unicycle_first_order_0_sphere
    start: [33.56703062440838, 229.97591850797863, 2.1327259005454593]
    goal: [138.76467022298183, 30.073322408635352, -2.2596209969559986]
  - type: unicycle_first_order_0_sphere
    start: [117.56275221215131, 216.0882877710783, 0.59873149334424]
    goal: [146.0885960151328, 219.3631040295825, -1.6144177075477968]
  - type: unicycle_first_order_0_sphere
    start: [80.2868250390753, 208.98124590010434, 3.0940266365807316]
    goal: [122.09746386598141, 94.14186419719167, 0.49976781998949527]
  - type: unicycle_first_order_0_sphere
    start: [117.40491456124118, 48.34732811228963, 1.8955557199540518]
    goal: [178.4658575525413, 33.872717507259225, 0.9473600230269543]
  - type: unicycle_first_order_0_sphere
    start: [53.77154821645204, 24.62462820789946, 1.2865046579572628]
    goal: [102.941897743349, 196.92362933398834, -1.0431685362194574]
  - type: unicycle_first_order_0_sphere
    start: [81.37539105388471, 215.79575063804373, 0.8330132601059357]
    goal: [132.08616271489186, 4.789041025580599, 2.3250497687706355]
  - type: unicycle_first_order_0_sphere
    start: [101.202871239206, 110.32805748565224, -2.647244492588702]
    goal: [138.93172519480592, 91.23506983666162, 0.6939907028756789]
  - type: unicycle_first_order_0_sphere
    start: [121.55466909217216, 142.9452369459478, 0.20165715104493165]
    goal: [89.68496386341194, 121.9606334985418, 0.6440415688425745]
  - type: unicycle_first_order_0_sphere
    start: [100.17181799127849, 58.32372555228689, 2.1771407727827006]
    goal: [104.51646586815949, 229.4743348650381, 1.950071040704061]
  - type: unicycle_first_order_0_sphere
    start: [85.25224202904782, 84.08159744638706, 1.4945731149693193]
    goal: [232.14022563851188, 183.66152725317374, -2.8551644529258136]
  - type: unicycle_first_order_0_sphere
    start: [122.91247392307909, 150.89472870135143, 1.9863155126137846]
    goal: [120.6438959403803, 189.44825841201114, -0.4482266792058258]
  - type: unicycle_first_order_0_sphere
    start: [41.09729106508968, 211.52995990523752, -2.607587493689128]
    goal: [97.31119332150612, 195.44616842555402, 2.6008708432993863]
  - type: unicycle_first_order_0_sphere
    start: [127.67248900764172, 174.08964758251398, -0.8758217858364561]
    goal: [189.61456243604184, 229.71432376052127, -2.7608979423129005]
  - type: unicycle_first_order_0_sphere
    start: [232.8924448079971, 17.189435976263624, -2.3507323555126254]
    goal: [142.9410732856112, 50.38264182240925, 2.7919221750793586]
  - type: unicycle_first_order_0_sphere
    start: [121.64102087602572, 9.323140640381604, 2.6965296170904667]
    goal: [97.71671772148844, 180.85385969212484, -2.160640637900298]
  - type: unicycle_first_order_0_sphere
    start: [80.7529774965394, 82.2591974254169, -2.6895832879711303]
    goal: [140.88017299084814, 6.757930390982879, -1.6433822733186156]
  - type: unicycle_first_order_0_sphere
    start: [111.52958890257375, 118.63251111072417, 0.9642187707335692]
    goal: [169.15036257742895, 48.49121624345197, -3.105066323031183]
  - type: unicycle_first_order_0_sphere
    start: [228.31506112914224, 20.07557005205903, 1.1410628658887827]
    goal: [10.811344857778236, 199.24485507214501, 0.9273096359688582]
  - type: unicycle_first_order_0_sphere
    start: [99.84243211149108, 32.31167021587002, 0.87527609916022]
    goal: [94.8717777788126, 169.2978221180862, -0.28330231353417235]
  - type: unicycle_first_order_0_sphere
    start: [75.56280669215704, 84.90558385363602, 1.6845776023112942]
    goal: [103.22364269011739, 195.32702079510764, 1.4323778026499099]
  - type: unicycle_first_order_0_sphere
    start: [198.16500587596644, 161.69603640480827, -1.253544207902578]
    goal: [32.37947713289687, 99.0110836377348, 0.31852911262902417]
  - type: unicycle_first_order_0_sphere
    start: [190.3212336797463, 190.8470631367946, -0.36512095664463873]
    goal: [31.31494524231936, 198.44485724803718, 0.26478811386113144]
  - type: unicycle_first_order_0_sphere
    start: [209.8803084000468, 78.45457791789937, -0.8249815251707724]
    goal: [194.09316924415802, 86.89804310649448, 0.07552436868135581]
  - type: unicycle_first_order_0_sphere
    start: [46.4802838075372, 169.98864891120365, 1.3254108199825385]
    goal: [193.82641550425882, 88.58165710726647, -1.0486365857320803]
  - type: unicycle_first_order_0_sphere
    start: [9.91634421356187, 219.40670786361014, 1.328076423194803]
    goal: [219.20925741620854, 57.79576279527718, -3.01462920976257]
  - type: unicycle_first_order_0_sphere
    start: [112.6974314913726, 216.29316676373375, -2.5395465359929146]
    goal: [46.90384435526958, 89.43809284933629, -2.8199665344281812]
  - type: unicycle_first_order_0_sphere
    start: [81.32805535178366, 93.80469483093883, 1.7546815472453208]
    goal: [139.28744357529948, 16.59181590286284, -2.4987243614004413]
  - type: unicycle_first_order_0_sphere
    start: [54.903509609192284, 186.0739911736035, -1.2972781508883429]
    goal: [68.99727852651395, 167.94413659331968, -0.6686959089187083]
  - type: unicycle_first_order_0_sphere
    start: [182.31642210841835, 107.52044182959888, -0.2399963746707967]
    goal: [17.203065129792943, 213.68381975980913, 0.9224464507577759]
  - type: unicycle_first_order_0_sphere
    start: [54.19767553734279, 107.9371858523772, 1.932250526814105]
    goal: [93.89847241992578, 65.7506421412639, -2.0254691205123763]
  - type: unicycle_first_order_0_sphere
    start: [180.97826150561937, 125.59215025676951, -2.2223066239164857]
    goal: [72.7459723030996, 166.13191381511686, -0.9658267844172173]
  - type: unicycle_first_order_0_sphere
    start: [93.22858579544693, 227.82408521687165, 0.4640254065015057]
    goal: [54.67799937449273, 21.574749477591606, -1.0637600159182212]
  - type: unicycle_first_order_0_sphere
    start: [158.78268077328988, 36.02067565326207, 0.28887565033214146]
    goal: [87.30415033804682, 103.03834792058073, 0.31514927690580974]
  - type: unicycle_first_order_0_sphere
    start: [103.13599272711569, 34.753167768193165, 0.37774081854989605]
    goal: [22.251473337575007, 95.14786006212688, -0.24007970648001198]
  - type: unicycle_first_order_0_sphere
    start: [94.15128268282719, 58.87462126762204, -0.09738199023385485]
    goal: [69.79045969239323, 179.32251614385086, -0.44457781111934525]
  - type: unicycle_first_order_0_sphere
    start: [69.0941357837718, 98.22145017369179, -0.9067615823958515]
    goal: [1.40148710927274, 209.79656639074696, -0.0072330972166656515]
  - type: unicycle_first_order_0_sphere
    start: [6.830293635835503, 192.02635392353326, 2.2077291488534305]
    goal: [65.61213337474217, 127.27241351428337, -1.4798294497221591]
  - type: unicycle_first_order_0_sphere
    start: [120.12261759604512, 152.71053632512445, -0.3098745328838879]
    goal: [185.09549933007932, 190.86728986477243, -1.7530855139981256]
  - type: unicycle_first_order_0_sphere
    start: [73.68459595109624, 145.41800814253622, -0.3276282452263799]
    goal: [75.83817259732238, 14.22427901417953, 1.0723407483647511]
  - type: unicycle_first_order_0_sphere
    start: [139.0927658333088, 135.56204171237667, -2.8252319970835162]
    goal: [109.46109690526664, 198.35212888188852, 3.006874125665301]
  - type: unicycle_first_order_0_sphere
    start: [22.076206433703177, 213.93067052068108, 1.400608476750711]
    goal: [51.17923823521367, 159.42518328970436, 1.5476806186029801]
  - type: unicycle_first_order_0_sphere
    start: [61.36352737358174, 194.31318046065266, 2.8106741927708727]
    goal: [147.50750511125116, 209.43769994104693, 2.601474771777383]
  - type: unicycle_first_order_0_sphere
    start: [43.163717752527845, 28.077145996869067, -1.7484635262056456]
    goal: [114.08878008999692, 73.66060496343533, 2.6789626908611224]
  - type: unicycle_first_order_0_sphere
    start: [122.17037225816094, 213.31183580579187, 1.2719264486078012]
    goal: [196.69126995847057, 179.92439294287044, 0.9994823333804659]
  - type: unicycle_first_order_0_sphere
    start: [147.155510575394, 188.91718566935796, 0.4659229861856282]
    goal: [73.19779570955666, 36.57288310521391, 1.819694147898427]
  - type: unicycle_first_order_0_sphere
    start: [84.46635130575694, 167.71967804573868, -0.4550786806809919]
    goal: [39.75877473652158, 162.38681292232087, -0.9596029390016207]
  - type: unicycle_first_order_0_sphere
    start: [171.5751870323039, 177.52376796691556, 1.7292489526281143]
    goal: [72.66875001421307, 212.79795202798888, -1.2459582974935055]
  - type: unicycle_first_order_0_sphere
    start: [45.924861513707135, 49.03396610060103, -0.19646090280038564]
    goal: [100.55407157092387, 56.21592569220103, 1.3445706786737635]
  - type: unicycle_first_order_0_sphere
    start: [112.76077767405097, 206.97696064617284, 2.1740752399004277]
    goal: [110.7965778967587, 107.95901386486234, 1.55957503119809]
  - type: unicycle_first_order_0_sphere
    start: [111.41700606908189, 179.72776553096816, -2.3226640551160678]
    goal: [187.85988205632486, 25.374252619299764, 2.083384856319423]
  - type: unicycle_first_order_0_sphere
    start: [167.51050856160762, 13.145789480744574, -0.9331423107898664]
    goal: [131.28383959783451, 212.74731908045374, -2.7929078329373636]
  - type: unicycle_first_order_0_sphere
    start: [197.05360833408324, 201.64533908912213, 1.1937755287594713]
    goal: [41.830223427687486, 67.40425125291051, -2.931092086580913]
  - type: unicycle_first_order_0_sphere
    start: [183.78124443130488, 123.42664512551752, -1.606636229548239]
    goal: [223.49753117432357, 68.55433585619244, 1.4041393427886053]
  - type: unicycle_first_order_0_sphere
    start: [101.50853152012078, 32.44162826167327, -3.051994184860074]
    goal: [26.604414059101014, 169.65800088786298, 0.0317398743498849]
  - type: unicycle_first_order_0_sphere
    start: [113.73995144926717, 178.4997571783776, 1.3338289759265782]
    goal: [4.6276482985281735, 79.90566117565635, 0.20442637444399914]
  - type: unicycle_first_order_0_sphere
    start: [57.30122357288706, 132.98890222345392, -1.6096867083365578]
    goal: [175.08325903863818, 181.73935729793268, -0.5247156633205643]
  - type: unicycle_first_order_0_sphere
    start: [192.4353206965882, 177.54517642217863, -0.3374623395759526]
    goal: [103.63352073339637, 74.6519126165977, 0.11478230926827804]
  - type: unicycle_first_order_0_sphere
    start: [232.35269382450778, 44.69619673366499, 0.9540395858462407]
    goal: [22.439676159444176, 154.13068763364072, -1.1005067094985015]
  - type: unicycle_first_order_0_sphere
    start: [198.2639905686805, 25.970465509719272, 2.7157428169870625]
    goal: [213.99080587471258, 226.10346961776835, -1.8006270356164902]
  - type: unicycle_first_order_0_sphere
    start: [193.86473252905927, 23.07087977745445, 1.3760464051394123]
    goal: [102.37023006902001, 27.780639175119333, -2.4427523749109814]
  - type: unicycle_first_order_0_sphere
    start: [27.072246963728116, 111.4635952134168, -0.2544897786304827]
    goal: [110.79944777051935, 144.15426899069845, -0.2025126821650325]
  - type: unicycle_first_order_0_sphere
    start: [8.765262646769933, 104.02144353584714, 2.194833157799178]
    goal: [119.01307439364534, 54.39497446762549, -1.6606026251508215]
  - type: unicycle_first_order_0_sphere
    start: [177.781143936503, 151.1207819989368, -1.3329299654779811]
    goal: [152.09022406363948, 192.33805994587806, -2.7709331746785693]
  - type: unicycle_first_order_0_sphere
    start: [135.54799147671875, 60.66449897810273, 0.7911996327079969]
    goal: [53.27058962151592, 25.306328808851326, -0.8553524586481083]
  - type: unicycle_first_order_0_sphere
    start: [126.5752548207062, 169.40221685160432, 0.43295813464129873]
    goal: [127.46091339321504, 157.55430032220048, -0.41500448788861544]
  - type: unicycle_first_order_0_sphere
    start: [173.4128342647868, 152.51301721438927, -1.0422210392115443]
    goal: [68.71696135013975, 224.92804570869788, -0.005516094791199855]
  - type: unicycle_first_order_0_sphere
    start: [40.66952576366257, 50.07009416780019, -1.1714686049768157]
    goal: [116.79467874901275, 29.964448496720344, -0.3148875304890346]
  - type: unicycle_first_order_0_sphere
    start: [40.18342947105526, 5.8622158553979045, -2.023920296584282]
    goal: [192.60514565397256, 142.08179462924394, -1.105872539250393]
  - type: unicycle_first_order_0_sphere
    start: [143.23761031284891, 102.3814047547082, 2.5098441217731224]
    goal: [179.08882858595254, 79.71762582455929, 1.1850781492988354]
  - type: unicycle_first_order_0_sphere
    start: [191.64836791192104, 37.852112920293784, 2.0094555156637144]
    goal: [9.203825376591311, 154.9571395854777, 1.1656618409788688]
  - type: unicycle_first_order_0_sphere
    start: [123.12517375134924, 216.04219969800087, -1.76983331880058]
    goal: [101.67664527193567, 171.16287228288283, 0.2739006645159203]
  - type: unicycle_first_order_0_sphere
    start: [229.07218739255578, 16.05662123510933, 1.604385380237443]
    goal: [208.87128696347878, 197.78775935195992, 2.0847545239745386]
  - type: unicycle_first_order_0_sphere
    start: [72.12076884963773, 50.2070722320287, -2.0907393847179536]
    goal: [96.85495308311853, 162.88275182275333, 2.958175897657351]
  - type: unicycle_first_order_0_sphere
    start: [70.26408501188348, 194.55823222556683, 2.331498004781169]
    goal: [110.7134034351079, 46.34742459584882, -2.613687543038708]
  - type: unicycle_first_order_0_sphere
    start: [95.4732924239747, 208.88825389700003, 2.76347380211247]
    goal: [13.093195076185834, 211.4134394914427, 0.1222952000307913]
  - type: unicycle_first_order_0_sphere
    start: [30.97442318663974, 114.11440910736958, 1.8877516299517323]
    goal: [143.30637382576293, 161.10181973577, -1.744021815756658]
  - type: unicycle_first_order_0_sphere
    start: [166.730087362574, 133.88317440222656, -1.7628440431590437]
    goal: [71.51539056678567, 49.3197557959265, -1.5977694643570173]
  - type: unicycle_first_order_0_sphere
    start: [210.57299236666026, 101.2946286659407, -2.197322772461554]
    goal: [169.64798554263658, 74.07307982397762, 1.162635851726888]
  - type: unicycle_first_order_0_sphere
    start: [100.82020997664274, 185.50118332614517, -1.2559430911311196]
    goal: [106.56593269255636, 28.26857080493079, -0.7326167430378185]
  - type: unicycle_first_order_0_sphere
    start: [44.11542724953687, 26.72006671651795, -1.2984679118517923]
    goal: [198.70774933814093, 108.48942069133889, 0.9224958660620297]
  - type: unicycle_first_order_0_sphere
    start: [78.97119399550697, 125.65186451287323, 1.6566259471560425]
    goal: [168.80924303223057, 161.33974687531864, 0.5210776642342534]
  - type: unicycle_first_order_0_sphere
    start: [132.0896285729055, 53.08503775760352, 2.4436587494528226]
    goal: [82.73891225212631, 152.59890723240792, -0.9191548299526566]
  - type: unicycle_first_order_0_sphere
    start: [223.22290454227323, 214.65474407584261, 1.608642488478365]
    goal: [20.974157492015504, 164.02715834060075, -0.09420993090766228]
  - type: unicycle_first_order_0_sphere
    start: [97.36971160725916, 152.78107730963882, -0.9790132427009777]
    goal: [117.49614056410711, 10.905660460177096, 1.295271332472674]
  - type: unicycle_first_order_0_sphere
    start: [64.41083907616807, 65.42411791997739, 2.545964366538672]
    goal: [209.03322559737248, 125.25675868749178, 0.2920599351978437]
  - type: unicycle_first_order_0_sphere
    start: [207.86168125841778, 19.322177530171373, 1.2366834773697581]
    goal: [118.94419553357358, 222.12127111022468, -2.1208367080831527]
  - type: unicycle_first_order_0_sphere
    start: [85.23147914681786, 152.9946059734864, 2.874668275667598]
    goal: [25.873841183625107, 88.24868558433933, -2.2601328003235523]
  - type: unicycle_first_order_0_sphere
    start: [88.42153085481678, 17.547365755315862, 0.007557752937982443]
    goal: [37.65597889618241, 149.29460663768268, 1.9665442933109079]
  - type: unicycle_first_order_0_sphere
    start: [91.8104249423295, 227.8636955075774, -2.866501822536931]
    goal: [211.83781066513245, 55.488137350931304, -1.8757538826217974]
  - type: unicycle_first_order_0_sphere
    start: [154.49762474482722, 205.23543876293425, 1.1655463007477733]
    goal: [150.7259114938084, 197.0553827777043, 3.0675448015918407]
  - type: unicycle_first_order_0_sphere
    start: [29.378075310522444, 118.40023071830798, -1.3019219192943163]
    goal: [198.18511581823913, 8.151118377316246, -0.42304335135625504]
  - type: unicycle_first_order_0_sphere
    start: [220.64131070789733, 124.12191802993318, 2.7417727819292317]
    goal: [55.03097444451844, 183.3194566582298, 0.32124602687166526]
  - type: unicycle_first_order_0_sphere
    start: [168.70589471355606, 89.25626016727908, 0.23591942149749645]
    goal: [155.3234469038913, 231.04625838260884, 1.3131181794393845]
  - type: unicycle_first_order_0_sphere
    start: [41.473919005074826, 52.32242633012198, 0.5215735628830571]
    goal: [148.50224284183187, 67.49102737966301, -1.0810810986205088]
  - type: unicycle_first_order_0_sphere
    start: [181.7433152684819, 89.76483211958147, 1.0176541179463081]
    goal: [164.2945253886528, 205.11404951842863, 1.3821084227149179]
  - type: unicycle_first_order_0_sphere
    start: [127.11261327865712, 215.48529909064013, -1.1971146842877574]
    goal: [163.1390376218462, 86.3065674151546, 1.0572005672337514]
  - type: unicycle_first_order_0_sphere
    start: [74.43465097770745, 6.7802321057286505, 2.5360508877369705]
    goal: [210.96489837054156, 187.808675739214, -1.0969540836523]
  - type: unicycle_first_order_0_sphere
    start: [148.7263563995002, 54.48458317218023, 0.9899188280287836]
    goal: [111.86913645732676, 130.1889859459112, -2.667461665908023]
  - type: unicycle_first_order_0_sphere
    start: [139.16063743295842, 219.8613941876289, 3.0308301309534142]
    goal: [85.3466327364717, 158.1588384600177, 1.7759463029479532]
  - type: unicycle_first_order_0_sphere
    start: [177.65661727966895, 155.59446350225193, -1.2708211106340548]
    goal: [16.68020407036049, 71.36659109937824, 0.7310297978803524]
  - type: unicycle_first_order_0_sphere
    start: [169.00028213735754, 190.324719865924, -3.1299847684711355]
    goal: [61.07773882926041, 143.89367205487773, 1.171278829134228]
  - type: unicycle_first_order_0_sphere
    start: [158.7387832743811, 38.24502168275995, 2.1171704570609773]
    goal: [70.0233973379476, 130.62260626856875, -2.5673750401840256]
  - type: unicycle_first_order_0_sphere
    start: [21.97841832860654, 17.35277166414046, -1.532881721713296]
    goal: [213.0448976948754, 212.66789054688059, -1.8714900942495638]
  - type: unicycle_first_order_0_sphere
    start: [22.839078603119184, 24.260968543481255, 3.0688961723915504]
    goal: [175.9467651926368, 133.80159714876808, 0.5082271299157206]
  - type: unicycle_first_order_0_sphere
    start: [83.00001202863153, 198.94616406418368, 0.024287911163977327]
    goal: [15.61915645177121, 201.73783813881823, -2.5074991127776007]
  - type: unicycle_first_order_0_sphere
    start: [49.631328804972455, 107.336021763442, -2.9410146505839654]
    goal: [133.78115008059444, 114.70643001106573, -0.3609771834751587]
  - type: unicycle_first_order_0_sphere
    start: [146.94196131033203, 218.4580360812588, 1.942103252091889]
    goal: [13.040262556284128, 175.62310059336792, -1.502271272466616]
  - type: unicycle_first_order_0_sphere
    start: [57.940262946832036, 63.7149246124353, -1.048646938076117]
    goal: [16.90590648048351, 188.52169876367964, -2.292757317534096]
  - type: unicycle_first_order_0_sphere
    start: [181.08922114852174, 129.19644799593195, -1.8655538635414217]
    goal: [231.31175254193585, 0.6875397565184739, -2.100053505367491]
  - type: unicycle_first_order_0_sphere
    start: [150.66025240941974, 149.10438891930121, -0.5074303507161031]
    goal: [105.01006431028914, 81.17691627781993, 2.9154329301186293]
  - type: unicycle_first_order_0_sphere
    start: [14.526237483333599, 124.34154028008176, -2.923228933813897]
    goal: [69.83316060402258, 112.87020002407172, -1.8834593899536047]
  - type: unicycle_first_order_0_sphere
    start: [187.3723444987171, 73.11236769236405, 1.8400515000205049]
    goal: [169.174415878004, 227.27296014318287, -1.3461994142312304]
  - type: unicycle_first_order_0_sphere
    start: [127.4037928507667, 36.129874630089155, -0.2554400223183877]
    goal: [77.45176273456684, 128.65249585620458, -0.316462916984634]
  - type: unicycle_first_order_0_sphere
    start: [60.05991384241256, 121.6038638513404, -2.450420933504295]
    goal: [182.622542476977, 187.06662681425817, -1.802156632201369]
  - type: unicycle_first_order_0_sphere
    start: [110.99858893523106, 62.55240875474882, -1.9220584073915097]
    goal: [206.90161415611024, 11.704217443712732, -1.3191568859150984]
  - type: unicycle_first_order_0_sphere
    start: [1.156988152282218, 131.4249255527779, -1.27205523789303]
    goal: [16.443976009469356, 162.16562106374843, 2.0227426918310023]
  - type: unicycle_first_order_0_sphere
    start: [224.92936225972798, 39.752317960215784, -1.6441402873177147]
    goal: [79.46219389218278, 189.98488259016523, -2.1580022357606943]
  - type: unicycle_first_order_0_sphere
    start: [157.9325179187243, 169.83295999905272, -1.8958938441607485]
    goal: [143.00125279219725, 56.35242104406847, -1.073575539015943]
  - type: unicycle_first_order_0_sphere
    start: [128.8313481114503, 192.7504268380363, 2.95284297405851]
    goal: [217.1081330544266, 89.66953991393326, -1.9907419176541512]
  - type: unicycle_first_order_0_sphere
    start: [177.7705387461217, 8.281324245439752, -2.168862415968521]
    goal: [190.8759022911815, 100.95642117168013, -0.24212955545371795]
  - type: unicycle_first_order_0_sphere
    start: [148.313757324273, 193.70721767762285, -2.7531271428476836]
    goal: [80.79444785074418, 157.98409272787353, -2.419459810354479]
  - type: unicycle_first_order_0_sphere
    start: [182.6759608474367, 132.01409305555484, 0.06107756435062894]
    goal: [37.06335428182509, 191.68283667693623, -0.8851794181464481]
  - type: unicycle_first_order_0_sphere
    start: [83.82427522553458, 217.12389733846624, -0.5129596937474075]
    goal: [155.05669644011107, 51.30423062388025, 1.3123656511370747]
  - type: unicycle_first_order_0_sphere
    start: [51.04447352142224, 187.08906308192562, -0.2709536174390159]
    goal: [59.093869429269525, 96.7349694417384, -3.0254503866417215]
  - type: unicycle_first_order_0_sphere
    start: [103.68145787249354, 186.67214697509985, -0.758291712378619]
    goal: [29.280505908188605, 213.40013814762557, 0.42268825424347467]
  - type: unicycle_first_order_0_sphere
    start: [51.54755355388354, 43.58557118232608, 2.817414068850862]
    goal: [138.02847465900643, 200.05714921337687, 0.3774100024766649]
  - type: unicycle_first_order_0_sphere
    start: [15.18938749725825, 18.017575772965323, 0.8767810759503538]
    goal: [221.81993777939172, 130.05565649282113, -1.5371800806951752]
  - type: unicycle_first_order_0_sphere
    start: [173.1341165765653, 99.45736590477824, 0.9463784060244302]
    goal: [79.24996128257803, 148.37622121096308, -1.3504932213443444]
  - type: unicycle_first_order_0_sphere
    start: [119.91182890740268, 126.64017297706914, 2.3364660207758554]
    goal: [60.82381012277995, 22.120464865525495, 1.4997956243490078]
  - type: unicycle_first_order_0_sphere
    start: [188.0938363795138, 57.32136688257676, -1.8233902205636021]
    goal: [35.12990671720179, 227.77913271145334, 2.0853986749710547]
  - type: unicycle_first_order_0_sphere
    start: [20.47881979850547, 229.21555996647638, -2.9034478287490675]
    goal: [188.94596858624027, 203.67255228526855, -2.451855220091563]
  - type: unicycle_first_order_0_sphere
    start: [155.5003208139841, 146.83223814256723, 1.6255035870270174]
    goal: [164.09046912121943, 107.22847002446225, -1.91583881022407]
  - type: unicycle_first_order_0_sphere
    start: [230.13207432023543, 215.1796268330958, -2.454756741506063]
    goal: [103.19567411017992, 63.878125283886675, 2.5634764006969153]
  - type: unicycle_first_order_0_sphere
    start: [221.36259801770984, 121.16316946915927, 0.03949975653845206]
    goal: [220.7140905925353, 189.91723227759203, 2.0527368573323956]
  - type: unicycle_first_order_0_sphere
    start: [67.60356074440395, 128.86676475863106, 1.82084677216936]
    goal: [211.4103541673851, 9.733699245083791, 1.972775917767554]
  - type: unicycle_first_order_0_sphere
    start: [77.4391213019754, 67.09826146672654, 2.8448214884678924]
    goal: [12.287544201741477, 101.61689469764598, 1.7248299628931747]
  - type: unicycle_first_order_0_sphere
    start: [176.83597580620855, 129.6575460951816, 2.8871868024453438]
    goal: [13.924728147771678, 124.66917783881361, 0.49386689174402765]
  - type: unicycle_first_order_0_sphere
    start: [99.23937785342817, 66.03836683138597, 3.065746423995141]
    goal: [162.18560282789863, 128.97016890138065, 1.5382205065723689]
  - type: unicycle_first_order_0_sphere
    start: [157.68956776690464, 80.04564953415804, 1.0931238760594368]
    goal: [199.97806165159096, 84.95766114291278, -0.38825479603729907]
  - type: unicycle_first_order_0_sphere
    start: [36.50930597543119, 110.90377007192981, -0.6215343284851449]
    goal: [221.1882409931917, 99.46249489204611, -0.5479967452803058]
  - type: unicycle_first_order_0_sphere
    start: [77.65635281979755, 62.98913202246683, 2.8047971648381607]
    goal: [72.6774630215742, 111.47426714846242, 1.811088865235579]
  - type: unicycle_first_order_0_sphere
    start: [163.69082812861166, 197.42262335430516, 3.1058210596425866]
    goal: [232.7014553404099, 172.3090174928289, 2.359984647975697]
  - type: unicycle_first_order_0_sphere
    start: [143.82398890092676, 97.89638879405376, -1.4731449669030139]
    goal: [36.93270090316093, 45.391260530506734, -2.7784404192418086]
  - type: unicycle_first_order_0_sphere
    start: [70.03497537106956, 148.63179477794537, -2.1120614999891014]
    goal: [189.49711271894773, 101.97906537118334, -2.480991843648399]
  - type: unicycle_first_order_0_sphere
    start: [43.5191300737628, 45.26525247347222, 1.0931815010435333]
    goal: [50.15417856780892, 224.90341094573387, 2.3757630595322565]
  - type: unicycle_first_order_0_sphere
    start: [28.8844675084472, 8.688930223214513, 1.2651868628725387]
    goal: [2.08230127406967, 43.40281821587484, 2.117402097670756]
  - type: unicycle_first_order_0_sphere
    start: [2.226132247803602, 57.01219165305413, -0.32890765581755144]
    goal: [206.47541419082933, 149.34808613395, 1.4733287809541906]
  - type: unicycle_first_order_0_sphere
    start: [225.13931381188104, 56.11541793234369, -2.1598952573329204]
    goal: [144.14106961009304, 197.34647514857397, 1.1710387268660218]
  - type: unicycle_first_order_0_sphere
    start: [112.65635910735674, 171.66624228191074, -0.5224238486116985]
    goal: [19.435970710680632, 77.43507967582792, -2.861046394934668]
  - type: unicycle_first_order_0_sphere
    start: [63.39452493591843, 68.68519687554549, 0.25894935533094143]
    goal: [5.619594947964083, 23.153082415627452, 2.308261555054263]
  - type: unicycle_first_order_0_sphere
    start: [138.45935359186603, 63.857055224096214, 1.76469346941796]
    goal: [115.76229910691353, 90.14529365003233, -1.9551189825894482]
  - type: unicycle_first_order_0_sphere
    start: [130.9348115862409, 33.26449417283762, -0.0784342630065038]
    goal: [69.06908956507992, 127.9096623089223, 1.3607379851022676]
  - type: unicycle_first_order_0_sphere
    start: [151.19791853589538, 61.84255344478247, 2.18994278714594]
    goal: [213.0216000604574, 58.862579538528514, -1.5070999910778424]
  - type: unicycle_first_order_0_sphere
    start: [99.19524006539599, 159.2691478484987, 1.4906981451431536]
    goal: [183.06854314803712, 225.3061005322748, -0.3217903006237983]
  - type: unicycle_first_order_0_sphere
    start: [202.95184754013053, 199.61997124786873, -0.19942634047961372]
    goal: [41.639661223888474, 92.57378177545944, 1.9465221459594]
  - type: unicycle_first_order_0_sphere
    start: [219.59935591143164, 43.61716050284325, 2.2151637739335195]
    goal: [165.78868937648826, 10.716303993835643, -2.4080622612761178]
  - type: unicycle_first_order_0_sphere
    start: [150.96930836167834, 60.376036401914554, -1.8531964661943856]
    goal: [189.47803894286702, 185.788780463779, -0.7399590821470907]
  - type: unicycle_first_order_0_sphere
    start: [49.033735835819776, 110.55353847408306, -0.11774648670794585]
    goal: [184.24393742721537, 220.53506359690675, 0.08799637314226993]
  - type: unicycle_first_order_0_sphere
    start: [124.98635900631315, 34.88659015183331, 2.681807000227451]
    goal: [43.916992000889856, 59.880963115551495, 2.2542335626608967]
  - type: unicycle_first_order_0_sphere
    start: [32.43110769103407, 226.69846122893898, 0.8986910468385734]
    goal: [6.49407506236122, 5.696967125052944, -2.9669072733663997]
  - type: unicycle_first_order_0_sphere
    start: [228.77878953683074, 190.7645790863606, 2.9269807750444503]
    goal: [108.94158558235047, 127.62152475979576, 1.0428192459153873]
  - type: unicycle_first_order_0_sphere
    start: [227.52859760321695, 175.00971746679204, 2.5317951474452833]
    goal: [209.4395755134535, 18.26608736795078, 2.362376667732428]
  - type: unicycle_first_order_0_sphere
    start: [151.14515318126007, 13.226363588895168, 0.3039225983380214]
    goal: [10.113327792569603, 223.4963736352757, 2.6858679722467844]
  - type: unicycle_first_order_0_sphere
    start: [98.54961278648709, 100.7254673110482, -2.40027522031341]
    goal: [196.46664150471474, 7.655289632996029, -2.6382672356514045]
  - type: unicycle_first_order_0_sphere
    start: [191.17616620774686, 126.12045001023394, 1.7614839134737688]
    goal: [33.66387859234173, 224.453464120303, -0.7724044189593355]
  - type: unicycle_first_order_0_sphere
    start: [201.84760919627462, 24.25077320554924, 2.8575129986261647]
    goal: [53.55651841309934, 196.7018941304038, 2.749075742267328]
  - type: unicycle_first_order_0_sphere
    start: [96.67802408055378, 37.76884874353714, -1.9224444794348963]
    goal: [220.21934657173108, 49.46766235113668, 1.446356047868088]
  - type: unicycle_first_order_0_sphere
    start: [210.30512679992245, 180.45269806711968, 2.7510123443291876]
    goal: [187.20691395452084, 85.8572981404017, -1.9125758262043455]
  - type: unicycle_first_order_0_sphere
    start: [54.5560718808307, 184.48819888056116, -1.5181462847625153]
    goal: [196.95402688489867, 67.71999882605051, -0.29498787954207817]
  - type: unicycle_first_order_0_sphere
    start: [158.78244973843402, 145.48249305269022, -0.28023296347250204]
    goal: [8.085316645079622, 46.21326877008269, -2.937625068416659]
  - type: unicycle_first_order_0_sphere
    start: [51.52449452560883, 104.2740855775819, 2.5586164937685414]
    goal: [55.65821243315824, 204.9635636733233, -2.4579871723193527]
  - type: unicycle_first_order_0_sphere
    start: [207.19894629340473, 107.19728757862593, -2.638749040227834]
    goal: [6.002465750410438, 186.34615871033458, 1.9727256624343754]
  - type: unicycle_first_order_0_sphere
    start: [224.0275185379488, 206.0410400097252, 2.8666707331920733]
    goal: [129.65232786868557, 186.57269657390066, 0.991237672965088]
  - type: unicycle_first_order_0_sphere
    start: [84.75789328632388, 113.2214332511666, -1.7914683322424878]
    goal: [231.12599800916513, 183.07435588210308, 2.3372193930690903]
  - type: unicycle_first_order_0_sphere
    start: [3.749181130282961, 208.388695976976, 3.0296734210311795]
    goal: [229.46237257683654, 42.567421679458555, -0.12173756882091435]
  - type: unicycle_first_order_0_sphere
    start: [222.34553124555532, 222.886393147031, 1.0057210155719485]
    goal: [170.32183669571995, 31.024032784975425, 0.8726915765043257]
  - type: unicycle_first_order_0_sphere
    start: [142.9189236620147, 160.63175714643543, -0.4187521266750047]
    goal: [130.20703769235627, 232.9153412466193, 1.201675358503322]
  - type: unicycle_first_order_0_sphere
    start: [64.24281627304507, 179.61857680716358, 1.2744069567583285]
    goal: [195.6623650499003, 5.66481668197032, -0.4777560877135456]
  - type: unicycle_first_order_0_sphere
    start: [15.950954717554975, 220.061747533337, -2.49094072412975]
    goal: [136.3190583784662, 87.10915926108416, -2.548890788640215]
  - type: unicycle_first_order_0_sphere
    start: [175.7029189707057, 175.24578760530912, 0.5018964175950753]
    goal: [148.8797491134319, 35.115218060708514, 0.7512369478376515]
  - type: unicycle_first_order_0_sphere
    start: [215.39071971469224, 172.5342470807315, -1.5358465696158194]
    goal: [66.15252237807978, 75.5821304629993, -0.7446960250639227]
  - type: unicycle_first_order_0_sphere
    start: [186.32218147911271, 41.945140358353626, 1.763284244697787]
    goal: [212.8906450893984, 169.76315177459776, -2.4035648562107985]
  - type: unicycle_first_order_0_sphere
    start: [71.05670423135145, 117.4798186791271, -2.290941436533464]
    goal: [179.58803473654802, 59.954975966360976, 2.979483906332546]
  - type: unicycle_first_order_0_sphere
    start: [124.4306294198729, 195.9621668137072, -3.025149448093426]
    goal: [25.853394376499367, 210.634382007385, -1.8307101520534252]
  - type: unicycle_first_order_0_sphere
    start: [31.642265023586507, 154.1692701916495, -2.6144441131044354]
    goal: [52.2005492735838, 130.34527753144167, -1.7362061808542912]
  - type: unicycle_first_order_0_sphere
    start: [70.55788176828763, 45.050599307113124, -1.1794627659958048]
    goal: [103.99420934105842, 88.16521253821814, -2.4131393496882714]
  - type: unicycle_first_order_0_sphere
    start: [130.84158095474228, 140.28579616849862, 0.6217683922810671]
    goal: [70.40246314284262, 56.190658128197306, 1.232790831456935]
  - type: unicycle_first_order_0_sphere
    start: [96.94325312275949, 209.018202927254, 0.014354022000558242]
    goal: [69.39304002897602, 50.78699070051777, -1.6015140294348182]
  - type: unicycle_first_order_0_sphere
    start: [172.2237293454965, 138.0264744158887, 1.0060582944263583]
    goal: [210.10777234079478, 6.532972460461349, -0.689267877286845]
  - type: unicycle_first_order_0_sphere
    start: [107.36038566624572, 190.88852548819028, -0.10435165086954656]
    goal: [133.714134169102, 161.1188231248576, -0.5310531228582351]
  - type: unicycle_first_order_0_sphere
    start: [206.20362572284168, 20.060839722755627, -2.508661788776348]
    goal: [11.694590508659891, 157.3272950101975, -0.7130488851463492]
  - type: unicycle_first_order_0_sphere
    start: [153.8723596717222, 70.1590784473149, 0.47940102487227243]
    goal: [167.58136566888692, 42.27998428600921, 2.311628885097929]
  - type: unicycle_first_order_0_sphere
    start: [23.128137991493137, 21.4908300227491, 0.9716687326358953]
    goal: [218.50351531838717, 71.50185825514338, 1.0270059758216457]
  - type: unicycle_first_order_0_sphere
    start: [154.2102330300191, 45.42466434998395, -1.8996979161430272]
    goal: [28.582654044640066, 131.38879017436898, -2.033951091289784]
  - type: unicycle_first_order_0_sphere
    start: [159.09723547732662, 19.041567115522614, 0.9133315030614337]
    goal: [122.54164293275835, 188.32131210990292, 0.3398474063346377]
  - type: unicycle_first_order_0_sphere
    start: [75.76419972454171, 120.59036171225893, -0.5937928012924791]
    goal: [146.80964980199477, 118.18384889251999, -2.629300532097775]
  - type: unicycle_first_order_0_sphere
    start: [17.75681598701758, 163.90670083495803, 1.7346164256147034]
    goal: [147.59091701582918, 114.1128121896793, 0.4862430233658319]
  - type: unicycle_first_order_0_sphere
    start: [147.79903104932242, 24.672223204097143, 2.690806926228624]
    goal: [76.05603731614403, 111.0122621141341, -0.6145089243909205]
  - type: unicycle_first_order_0_sphere
    start: [117.48431505360523, 220.11762154791117, -1.4372866660264756]
    goal: [156.94049722299928, 144.99677933110186, -1.6699687329563877]
  - type: unicycle_first_order_0_sphere
    start: [188.8905426289073, 196.6613208180429, 2.73732050511847]
    goal: [188.9140867247317, 113.5573289722378, -2.470453174860244]
  - type: unicycle_first_order_0_sphere
    start: [193.7859950535522, 133.87042088423394, 2.6036443509846663]
    goal: [99.5345272600668, 5.5802873790488645, -1.2880938683573222]
  - type: unicycle_first_order_0_sphere
    start: [221.9872015588211, 46.88396305002306, -2.335349896559617]
    goal: [44.777362900091525, 70.0506230194779, -0.17072729411858845]
  - type: unicycle_first_order_0_sphere
    start: [124.22654580856832, 142.97024778299698, -3.0712088981107937]
    goal: [117.8059520254192, 181.56983199789065, 1.6222857092328642]
  - type: unicycle_first_order_0_sphere
    start: [17.193371814650163, 124.342122527303, 2.2497599515020354]
    goal: [124.52383112132078, 231.51022915128675, 0.4312059298668509]
  - type: unicycle_first_order_0_sphere
    start: [6.1409714336448005, 25.07478299244385, -1.6122225998518407]
    goal: [12.632192196622327, 63.054222238223936, -0.781814623590448]
  - type: unicycle_first_order_0_sphere
    start: [191.7020378250673, 138.3454690731523, 2.167732404112722]
    goal: [133.30625485206204, 71.38515552110523, -1.2728211041112556]
  - type: unicycle_first_order_0_sphere
    start: [108.25522472903671, 210.149455006932, -1.8950688091950465]
    goal: [167.26688664745234, 73.10787772602865, 0.6183020377619188]
  - type: unicycle_first_order_0_sphere
    start: [125.27226341209882, 160.69105392918522, -0.8810914114710688]
    goal: [66.61987794358728, 89.56504600502126, -2.4155513167883274]
  - type: unicycle_first_order_0_sphere
    start: [29.659368837823138, 192.4843220814071, 2.892868516866142]
    goal: [14.7753165768893, 18.597565187405447, 2.4380648188605694]
  - type: unicycle_first_order_0_sphere
    start: [98.78011360048811, 120.30393313299032, -2.8727077891516175]
    goal: [124.78250843355558, 126.18695005840034, 2.261945834344205]
  - type: unicycle_first_order_0_sphere
    start: [170.53486047503918, 39.467027917917775, 0.16101255667974224]
    goal: [186.621984063192, 87.7247907616626, 2.2076941877979896]
  - type: unicycle_first_order_0_sphere
    start: [113.22516368568103, 5.724224412387168, -1.6853902411985715]
    goal: [81.61486624723678, 186.44943286438775, 1.3824390505235016]
  - type: unicycle_first_order_0_sphere
    start: [179.17873195168505, 157.4224716498665, 0.6721768380520046]
    goal: [59.583997296594205, 57.78880862289651, 0.9424309917106717]
  - type: unicycle_first_order_0_sphere
    start: [168.8955141366098, 220.24361965581764, -1.9182862146223123]
    goal: [27.526342606120114, 193.0889588835967, 0.7412428058586089]
  - type: unicycle_first_order_0_sphere
    start: [3.974110778638676, 170.50982394478294, -2.0188567978076564]
    goal: [221.69272636951914, 95.59481020405511, -2.506065914520067]
  - type: unicycle_first_order_0_sphere
    start: [127.76983552006159, 135.3897889834021, -2.374010674938531]
    goal: [85.09014940618684, 100.29234294089657, -2.781724102673091]
  - type: unicycle_first_order_0_sphere
    start: [202.91111062244104, 121.15798050454764, 0.5334368640705356]
    goal: [222.86944961633742, 59.75445021917134, -1.6223658555050338]
  - type: unicycle_first_order_0_sphere
    start: [224.9551253099877, 86.15058188045235, -0.08865064544564705]
    goal: [84.10666697604331, 146.79262460962883, -1.1797120322867345]
  - type: unicycle_first_order_0_sphere
    start: [215.52010317247695, 20.994730137638467, -2.800410965273106]
    goal: [54.383096167037095, 146.93175848636562, -0.5221421768808878]
  - type: unicycle_first_order_0_sphere
    start: [135.10745728773261, 32.796009072362786, -0.7838759694079145]
    goal: [76.16794885824697, 181.28685097828688, 1.6007074245766315]
  - type: unicycle_first_order_0_sphere
    start: [137.95564877196082, 171.09544760568448, -1.904016332740981]
    goal: [184.89483662066493, 202.3582129017318, 2.414758339836963]
  - type: unicycle_first_order_0_sphere
    start: [200.06413244970534, 9.261195358623873, -2.2009610651382423]
    goal: [134.35532309267916, 165.1737280523675, 0.19107013952754315]
  - type: unicycle_first_order_0_sphere
    start: [100.72413852334968, 214.80767298827433, 2.5715078219078116]
    goal: [20.37621770586853, 106.86247144448001, -2.912206450249805]
  - type: unicycle_first_order_0_sphere
    start: [134.1393252782998, 189.63537464197933, 1.4969470369373115]
    goal: [86.49400688070052, 62.54871031796703, 0.727558541953722]
  - type: unicycle_first_order_0_sphere
    start: [69.72428592492945, 21.08483088600219, 0.6116364894543711]
    goal: [94.0893055600773, 18.68192261995449, 0.18998380383669344]
  - type: unicycle_first_order_0_sphere
    start: [120.62697136424563, 160.66244715012854, 0.9229797618658981]
    goal: [44.51114664033171, 211.09121479129632, -2.6281046604327534]
  - type: unicycle_first_order_0_sphere
    start: [103.41672396469605, 167.6586358187712, -1.8755507325450005]
    goal: [145.95136610951783, 72.49180625272542, 1.308671301056786]
  - type: unicycle_first_order_0_sphere
    start: [2.403880923034992, 95.29678564526877, -2.8711614477194787]
    goal: [134.6437595960768, 56.95321318902186, -0.5764177892105957]
  - type: unicycle_first_order_0_sphere
    start: [167.39963537923416, 96.47419424697117, -0.07521481148700326]
    goal: [32.57193172312296, 219.03685469543888, 2.5697765418647043]
  - type: unicycle_first_order_0_sphere
    start: [182.11293218393465, 217.94981215989938, -2.7918793284293706]
    goal: [216.48254456396444, 78.21513161438729, -0.6413195207816331]
  - type: unicycle_first_order_0_sphere
    start: [53.51729990902724, 59.94583400338024, -1.1564142573158047]
    goal: [208.15396539094107, 12.908710218756767, -2.9086509168074595]
  - type: unicycle_first_order_0_sphere
    start: [200.03240749974572, 204.1721316372579, -0.19939836782660647]
    goal: [136.634767504251, 34.407193485364886, 2.99415355523084]
  - type: unicycle_first_order_0_sphere
    start: [194.4964384403072, 100.31042403356551, 1.125559224926402]
    goal: [228.78296383190988, 59.86261068552525, -0.6974473979541549]
  - type: unicycle_first_order_0_sphere
    start: [74.60313079653783, 152.9281540851497, 1.7844710628206526]
    goal: [211.30223441716336, 231.81083955162384, -0.8414216413396653]
  - type: unicycle_first_order_0_sphere
    start: [216.64395531769003, 26.355002224330082, -2.3631036093974718]
    goal: [97.71914565523305, 151.3370041748337, -1.2756515623568647]
  - type: unicycle_first_order_0_sphere
    start: [143.1626168618644, 42.398458768451114, -1.7638263704090296]
    goal: [159.0816885071476, 191.50026471611483, -1.5021822739796202]
  - type: unicycle_first_order_0_sphere
    start: [15.50708051206528, 170.84708072526556, 2.847622119541195]
    goal: [93.64823157859597, 146.6114145254278, -0.936951898337758]
  - type: unicycle_first_order_0_sphere
    start: [49.00567456487523, 144.28734248653666, 0.3297878673825281]
    goal: [186.34596792675057, 92.46956244949786, 1.9813669885238738]
  - type: unicycle_first_order_0_sphere
    start: [135.5346814429659, 175.3662242511805, -0.0012975308654818996]
    goal: [57.09471385286987, 149.53933110794586, 2.3730188477020144]
  - type: unicycle_first_order_0_sphere
    start: [122.22544149625114, 64.07581278356484, -2.3354124920920274]
    goal: [92.09032588641647, 183.13424190202286, -1.66551756855375]
  - type: unicycle_first_order_0_sphere
    start: [120.37666093438028, 229.8888629540521, 0.6820792224620749]
    goal: [113.6047237063805, 78.10479463389284, 0.9844777846691635]
  - type: unicycle_first_order_0_sphere
    start: [116.40658971454909, 28.794583412723405, -2.724510063176141]
    goal: [158.2674049867476, 161.68460447519402, -0.1260520317562004]
  - type: unicycle_first_order_0_sphere
    start: [186.72139738224993, 168.88916274922707, -2.55541878707462]
    goal: [90.06860404457152, 209.26460554555433, -2.8739363033696197]
  - type: unicycle_first_order_0_sphere
    start: [208.90603840298223, 168.01740205897727, -0.7735856211924843]
    goal: [134.22713678704713, 134.84495297883794, 3.073249264930605]
  - type: unicycle_first_order_0_sphere
    start: [110.2570218270098, 225.6790683475765, 0.03878079023177339]
    goal: [228.43770098846514, 94.26209379499674, -1.6826260996323368]
  - type: unicycle_first_order_0_sphere
    start: [123.09300535277652, 77.09411669162448, -0.42200753498386057]
    goal: [227.87366171075848, 169.54700661957872, 3.068335718558231]
  - type: unicycle_first_order_0_sphere
    start: [208.2238492742604, 207.77361393807342, -1.0042631293800341]
    goal: [72.59812753755287, 90.45822038960968, 1.7898478076403608]
  - type: unicycle_first_order_0_sphere
    start: [212.5930190833959, 140.4502334568055, -2.2653954079850815]
    goal: [114.1405602600702, 71.81467360075717, -2.3517786194526478]
  - type: unicycle_first_order_0_sphere
    start: [25.166704784057025, 45.6237731559412, -2.6082968147700965]
    goal: [150.91509624766263, 30.739793719837127, -2.2116036756427913]
  - type: unicycle_first_order_0_sphere
    start: [55.98385632382325, 145.2314375435025, 0.876839143117202]
    goal: [126.42536869288683, 160.355790944941, -1.5438439269370496]
  - type: unicycle_first_order_0_sphere
    start: [139.74470553853413, 213.02154720520727, 2.100307409615774]
    goal: [141.5753260042935, 155.80156787218633, -1.425337104591845]
  - type: unicycle_first_order_0_sphere
    start: [186.01257453923685, 164.22832541596162, -1.4117770650671642]
    goal: [45.740637129029146, 170.04448376672397, -1.4565775809711392]
  - type: unicycle_first_order_0_sphere
    start: [170.31816235723244, 132.57817159515588, 2.2684057450220863]
    goal: [115.4540856943807, 46.87506199293551, -2.236817055574868]
  - type: unicycle_first_order_0_sphere
    start: [39.74037569233561, 61.19879372035836, -2.203990730218386]
    goal: [81.6916316427494, 207.62345041285235, 1.7619900745664125]
  - type: unicycle_first_order_0_sphere
    start: [226.88167904174196, 161.53919986865503, -2.689136647142451]
    goal: [221.59780747152746, 69.41449953159103, 1.5692704877293533]
  - type: unicycle_first_order_0_sphere
    start: [84.48227752254877, 177.08835845925503, -2.366445510997906]
    goal: [124.26618134246644, 206.22600358187728, -1.3112487278740297]
  - type: unicycle_first_order_0_sphere
    start: [212.37976680319684, 170.60716065983627, -1.5680575449958716]
    goal: [169.9784623082444, 213.63904955706568, 3.013537129411736]
  - type: unicycle_first_order_0_sphere
    start: [98.84559964072203, 98.87118743970984, -1.9890759568444543]
    goal: [66.75088820743848, 72.25706236493033, 2.8462437443708506]
  - type: unicycle_first_order_0_sphere
    start: [177.53888380610138, 196.06862500608798, 1.7139462201092508]
    goal: [97.3650788272358, 217.0949688830126, -0.7706210481628619]
  - type: unicycle_first_order_0_sphere
    start: [212.5719490414284, 97.25546163784217, -0.7934314060109986]
    goal: [72.49677954799034, 110.07112321710845, 0.4432901207917461]
  - type: unicycle_first_order_0_sphere
    start: [17.841959885120083, 24.274859221046682, -2.9603668416914504]
    goal: [180.2454399547035, 155.66894103292006, -2.1946218005688998]
  - type: unicycle_first_order_0_sphere
    start: [78.06255669374269, 206.76603192516603, -1.7311531009305616]
    goal: [197.8903560002486, 124.16581882781317, -0.8729676785216958]
  - type: unicycle_first_order_0_sphere
    start: [143.44819894664994, 7.086519313634482, -1.9589237145276632]
    goal: [151.96406176714223, 9.363754265782717, 2.4625998210745736]
  - type: unicycle_first_order_0_sphere
    start: [158.19544287951226, 166.88807094634254, -1.4126940821311627]
    goal: [58.984736922744894, 27.699173486949636, -2.806932095610829]
  - type: unicycle_first_order_0_sphere
    start: [208.65937910009833, 154.0552910163568, -2.153040397054164]
    goal: [132.5763217083129, 213.5844369638926, -0.4248182471692963]
  - type: unicycle_first_order_0_sphere
    start: [109.10220051173862, 24.56610408251478, 0.6989425691592674]
    goal: [203.52658440706483, 197.09852622167955, 3.041742643290327]
  - type: unicycle_first_order_0_sphere
    start: [21.950393846819555, 154.50476511858173, -1.9483988011331168]
    goal: [229.73232820945032, 39.64908241939922, -2.086091424102155]
  - type: unicycle_first_order_0_sphere
    start: [30.954508715924874, 157.77109129171194, -0.7158795668328524]
    goal: [197.72782323547474, 220.17408894164095, 2.397539088866517]
  - type: unicycle_first_order_0_sphere
    start: [114.53814216466206, 172.15037081416384, -2.3674918571996595]
    goal: [17.27730514216016, 44.1527611301974, 0.6810364162633786]
  - type: unicycle_first_order_0_sphere
    start: [188.435764459294, 223.12713525637508, 1.56052852612902]
    goal: [8.467506383769, 74.40288716723825, -1.0182508694281096]
  - type: unicycle_first_order_0_sphere
    start: [58.502250726721456, 74.04728415458074, -1.503251907267593]
    goal: [2.34346029631489, 173.6304360651839, 1.0341498701378908]
  - type: unicycle_first_order_0_sphere
    start: [199.06936502538707, 226.28422527027251, -3.017294901881745]
    goal: [199.18903833424724, 176.6621030031856, 0.452318314784391]
  - type: unicycle_first_order_0_sphere
    start: [122.37701927427237, 158.97385304645863, -2.8000854905703028]
    goal: [143.30669478350137, 148.0833504675514, 0.8802936486209845]
  - type: unicycle_first_order_0_sphere
    start: [163.09301468115734, 83.65735991661316, 0.892686343565452]
    goal: [48.04064230752489, 75.98221550674936, 1.1056537963344297]
  - type: unicycle_first_order_0_sphere
    start: [107.32031527423598, 205.35087660150282, -1.009349251217916]
    goal: [62.51093110650667, 14.736003178128765, -2.382952375414026]
  - type: unicycle_first_order_0_sphere
    start: [190.89528140915394, 154.69579091191736, 0.8740964681140806]
    goal: [84.40385536809576, 178.26205278452744, -1.9153631392960335]
  - type: unicycle_first_order_0_sphere
    start: [37.32391840448323, 53.03739597227962, -0.7029103779363872]
    goal: [161.35060484845462, 164.57267862095458, -2.505993732928083]
  - type: unicycle_first_order_0_sphere
    start: [7.168558920764129, 39.59989779062441, 2.135529598105933]
    goal: [129.51320096651614, 177.51563256115523, 2.513363599997816]
  - type: unicycle_first_order_0_sphere
    start: [73.53098495168501, 14.814984990647181, -0.3190790632077034]
    goal: [172.53873163776714, 6.56035649215058, -3.0641205024081333]
  - type: unicycle_first_order_0_sphere
    start: [6.272571604254579, 39.332235480593866, -0.6231725976323514]
    goal: [160.14590979111222, 201.84864853409024, -0.6938304620043021]
  - type: unicycle_first_order_0_sphere
    start: [126.48327791009768, 171.01451927389743, 0.8116852365754514]
    goal: [94.45534068130037, 51.520744731975626, 2.0018469076667174]
  - type: unicycle_first_order_0_sphere
    start: [141.47895998380432, 89.32097206161681, 1.6680260122722332]
    goal: [66.0142651199445, 176.50662215145732, 0.9447517359979107]
  - type: unicycle_first_order_0_sphere
    start: [170.0504219868755, 41.25540986547609, -1.613627441197557]
    goal: [84.88469135464406, 128.18398617611527, -1.1461906608167816]
  - type: unicycle_first_order_0_sphere
    start: [22.528687334866817, 9.795896932917996, 1.6724789467066952]
    goal: [114.35108194748756, 163.6521760703135, 0.10521163406533862]
  - type: unicycle_first_order_0_sphere
    start: [128.30044720721736, 117.11819629340434, -0.5215580781327187]
    goal: [24.496195672277974, 59.88120613591048, -2.4824143971021124]
  - type: unicycle_first_order_0_sphere
    start: [23.387054577218873, 190.55480524940862, 0.2521899481911207]
    goal: [82.24292667230159, 206.77056871340426, 2.675323746167103]
  - type: unicycle_first_order_0_sphere
    start: [137.10800792084504, 59.435215493188664, 1.7787107073438921]
    goal: [138.00032095590817, 164.26885856856387, -2.357082550467866]
  - type: unicycle_first_order_0_sphere
    start: [212.97746911989077, 131.91703039288612, 1.011612492951933]
    goal: [120.02261232799145, 78.00972072238811, -1.2105980933627323]
  - type: unicycle_first_order_0_sphere
    start: [164.65298090590562, 127.23866107795821, 0.4647768259362537]
    goal: [175.95630949964143, 76.6450885247663, -0.5656033152332776]
  - type: unicycle_first_order_0_sphere
    start: [98.4728176640377, 87.08987942397674, 0.7789242040465618]
    goal: [198.31156772280968, 198.90979092603155, 2.412917286373836]
  - type: unicycle_first_order_0_sphere
    start: [188.94815457004628, 43.004529060803755, 2.480317533102622]
    goal: [144.58796666866675, 180.64790502372327, 2.5273454030675095]
  - type: unicycle_first_order_0_sphere
    start: [110.36108749295417, 187.70996192447697, 0.17607133560363586]
    goal: [23.274600050780144, 173.64375763850458, 2.478861400195716]
  - type: unicycle_first_order_0_sphere
    start: [147.46368198548487, 230.25912541675535, 0.5091333120318642]
    goal: [46.86008589654623, 230.63770697762766, 2.041365368385758]
  - type: unicycle_first_order_0_sphere
    start: [26.557493669722327, 191.36666987583828, -0.2446651772402504]
    goal: [172.56569697932454, 227.8071358252573, -0.6704169365842145]
  - type: unicycle_first_order_0_sphere
    start: [35.0344234008455, 183.52934429564118, -2.1442923163338725]
    goal: [127.72530084314312, 6.244453277075273, 1.9862772642522835]
  - type: unicycle_first_order_0_sphere
    start: [156.72598263776743, 88.28167449822449, -0.6542604239745402]
    goal: [24.879691522781897, 84.3742121659117, 3.054410577264238]
  - type: unicycle_first_order_0_sphere
    start: [73.76636281637711, 113.90103654041418, 2.300080660160221]
    goal: [144.24059324380818, 151.60219588714003, 2.0394048666419637]
  - type: unicycle_first_order_0_sphere
    start: [34.66950577267312, 43.3080748620567, 1.1830167984059372]
    goal: [146.908078402077, 137.3834875672247, 0.6063520002445459]
  - type: unicycle_first_order_0_sphere
    start: [41.49050563972944, 197.7725528202657, 1.3035229136402364]
    goal: [191.22981237719532, 167.53212939787724, -2.8160688136051464]
  - type: unicycle_first_order_0_sphere
    start: [166.10001719448658, 200.83429220029205, 1.2540166237462271]
    goal: [196.66738552884823, 24.254581156982436, -1.4862362153778184]
  - type: unicycle_first_order_0_sphere
    start: [174.88197119499264, 192.17200252337207, 2.4039641305051163]
    goal: [163.72725319824667, 59.76989025371544, 1.4717868584070315]
  - type: unicycle_first_order_0_sphere
    start: [217.924636100397, 43.580308480985664, -0.6444270342676046]
    goal: [140.42508432058753, 126.0714049152722, 3.007665060544701]
  - type: unicycle_first_order_0_sphere
    start: [164.27500033577638, 203.8067195995349, -2.2848839969814896]
    goal: [167.27791367485003, 3.5781572138035114, 2.0837324802545245]
  - type: unicycle_first_order_0_sphere
    start: [21.38647955218855, 14.634814090251966, 1.778310350008284]
    goal: [137.50473374797735, 62.47769737396056, 2.3534748451856426]
  - type: unicycle_first_order_0_sphere
    start: [215.39383682713557, 162.79054587036754, 1.0820712056262112]
    goal: [149.89284310046267, 132.30740468128516, -2.072808941194222]
  - type: unicycle_first_order_0_sphere
    start: [39.68434900374078, 84.55995749692691, -0.7845228103411293]
    goal: [17.9990081734794, 52.18725823241239, 1.3807553511912918]
  - type: unicycle_first_order_0_sphere
    start: [31.746523996820958, 76.96870449362734, -2.4985868653929195]
    goal: [91.12148545008321, 6.058911683130679, -1.973427867853057]
  - type: unicycle_first_order_0_sphere
    start: [188.31186688695936, 95.86591653463155, 1.288161656412841]
    goal: [114.71170776626299, 27.220344008445178, -0.4239846380629597]
  - type: unicycle_first_order_0_sphere
    start: [50.2253898584384, 11.721981584849006, 1.0753548015851688]
    goal: [170.8124697838378, 97.22094588734126, 0.6300561026594513]
  - type: unicycle_first_order_0_sphere
    start: [130.50865798152114, 74.25352777101844, 1.2696419957183567]
    goal: [10.286846499145918, 28.483062613423094, 1.2880770576770217]
  - type: unicycle_first_order_0_sphere
    start: [52.97347427505557, 85.4793002188356, -1.5201406165684936]
    goal: [159.4779929794294, 167.60036350860332, -1.895552297983378]
  - type: unicycle_first_order_0_sphere
    start: [58.22706835464071, 99.47115002753442, -2.1520273572858652]
    goal: [65.12047467145906, 166.69611914674124, 2.3898180912698974]
  - type: unicycle_first_order_0_sphere
    start: [143.01588181515436, 117.21653784408825, -1.443630887631331]
    goal: [85.64749451656117, 47.01138034233121, 0.029920366311821933]
  - type: unicycle_first_order_0_sphere
    start: [133.3484910741981, 38.63182368780832, -1.621043755900684]
    goal: [160.88682741128588, 182.65870256248365, -1.1548098806935505]
  - type: unicycle_first_order_0_sphere
    start: [19.292579619021964, 42.657631093568895, 1.2969089917143366]
    goal: [79.8317332710934, 45.35439951490089, -1.978846281330512]
  - type: unicycle_first_order_0_sphere
    start: [170.27491476928697, 10.122327761887432, -2.4827238300455816]
    goal: [126.11778396118567, 215.28258621561793, 2.3713797662563882]
  - type: unicycle_first_order_0_sphere
    start: [4.677303768615022, 116.72644518313886, -2.4912941379835694]
    goal: [27.831702146233724, 130.0531884314877, 1.0565219909849803]
  - type: unicycle_first_order_0_sphere
    start: [118.9609523901381, 73.99846256514857, 2.1966289031505726]
    goal: [194.29445965932015, 211.49977377691502, 0.24280423180150912]
  - type: unicycle_first_order_0_sphere
    start: [151.84007726093162, 166.04706404974456, 0.7336602507533572]
    goal: [76.83638096162841, 29.5932312680456, 1.574344158238702]
  - type: unicycle_first_order_0_sphere
    start: [19.647877745649115, 167.4860904204632, 1.8677193007542057]
    goal: [28.911797177373657, 24.929650837735682, -2.1540116583374354]
  - type: unicycle_first_order_0_sphere
    start: [74.84186144789761, 79.94174827309594, 2.985693372363521]
    goal: [232.48182177974073, 143.89762606095502, 1.7813375386435801]
  - type: unicycle_first_order_0_sphere
    start: [104.61419396354403, 94.5834930826842, 0.5275466481303703]
    goal: [59.48365610944029, 77.49001588331689, 1.5535238187235993]
  - type: unicycle_first_order_0_sphere
    start: [29.77019157920034, 128.9608983224342, -1.0574377970037694]
    goal: [46.72996367318271, 43.64655155060167, -0.40642383772829493]
  - type: unicycle_first_order_0_sphere
    start: [89.54524102050779, 93.08783679075083, -0.32270548193110526]
    goal: [37.95784753329646, 108.96910209055818, -0.46570153039472917]
  - type: unicycle_first_order_0_sphere
    start: [228.15248787152797, 85.5893250000496, 1.6456364764892424]
    goal: [66.36652768363112, 117.66933259101138, 2.012289440719316]
  - type: unicycle_first_order_0_sphere
    start: [15.077534688430951, 218.0430973068884, 2.8238727552127942]
    goal: [77.35913779168945, 37.31908610492852, -0.7595441112686934]
  - type: unicycle_first_order_0_sphere
    start: [56.86376141212697, 129.74750711777634, 2.6031205518861826]
    goal: [134.26220120435693, 209.4574412613182, 2.9024786794048385]
  - type: unicycle_first_order_0_sphere
    start: [151.32099763958314, 43.88768349954552, 0.776909957866248]
    goal: [84.12197998261205, 121.97985139602844, -2.1703609262396037]
  - type: unicycle_first_order_0_sphere
    start: [84.31901220618778, 121.6539829537126, -1.7506119892993581]
    goal: [152.16735427817653, 148.89086892830235, -2.8072042506363997]
  - type: unicycle_first_order_0_sphere
    start: [111.02892051905937, 39.1597379899393, -2.7571417911503953]
    goal: [126.1226425075037, 74.93792237890922, -0.30977107651592384]
  - type: unicycle_first_order_0_sphere
    start: [61.102380502872926, 53.67751941855194, -2.088230255290619]
    goal: [5.265583063618305, 222.87776058712967, 1.704620215088343]
  - type: unicycle_first_order_0_sphere
    start: [161.76258222485237, 89.24125255969648, 0.995873541150095]
    goal: [138.24144115181372, 70.3443174544279, -2.8401967408487545]
  - type: unicycle_first_order_0_sphere
    start: [144.91076190958876, 93.48219137006288, 2.5542146773744347]
    goal: [48.13256745843619, 195.91693211897393, -0.8729826010938395]
  - type: unicycle_first_order_0_sphere
    start: [144.45498935059658, 162.1518721713179, 2.6746827215669002]
    goal: [228.7770775024172, 213.56146053988942, -0.8050532214156148]
  - type: unicycle_first_order_0_sphere
    start: [78.99575811958438, 96.52966972937274, 0.5837196749127238]
    goal: [228.42994377796117, 144.34602497721988, -1.1491862466121643]
  - type: unicycle_first_order_0_sphere
    start: [6.523009140078341, 226.67426367405807, -2.591611143637486]
    goal: [145.76806454087966, 29.951415902492336, -1.2082271151801793]
  - type: unicycle_first_order_0_sphere
    start: [164.09343356514827, 135.140576152863, -0.5618182611146731]
    goal: [200.78401446395927, 142.07819332805062, -2.961312492602115]
  - type: unicycle_first_order_0_sphere
    start: [30.820700425907788, 198.33245751318623, 3.0749963653303105]
    goal: [88.67569497776176, 32.95458059328466, 0.19259127967753065]
  - type: unicycle_first_order_0_sphere
    start: [54.39072901128279, 29.873891340035616, -2.409915051716795]
    goal: [93.10444636209711, 209.735655815756, 0.03439965541854173]
  - type: unicycle_first_order_0_sphere
    start: [57.45544186848917, 62.82254734642843, 0.13693331302018708]
    goal: [158.07800665822228, 61.49332241745766, 2.2521159655101064]
  - type: unicycle_first_order_0_sphere
    start: [168.36567879259337, 134.8164654911127, 1.0862803141871895]
    goal: [209.58730430358435, 120.38204077242307, -3.0206879036882177]
  - type: unicycle_first_order_0_sphere
    start: [13.725187581401041, 86.08069036662555, 2.2789657874932034]
    goal: [222.79090770350325, 206.24341805748867, 0.7958424253106151]
  - type: unicycle_first_order_0_sphere
    start: [20.47912053401061, 161.02000272945472, -1.238655623303688]
    goal: [68.33075502773534, 120.67008315349035, -2.3690418392449395]
  - type: unicycle_first_order_0_sphere
    start: [69.25671086791407, 214.30922716690839, 0.7421564743834725]
    goal: [140.8452487909733, 192.06663193270597, 2.0950971743455]
  - type: unicycle_first_order_0_sphere
    start: [179.34367402233906, 45.355466121001974, -2.366330685065506]
    goal: [3.414044085988673, 153.97702218036324, 0.0897211332260417]
  - type: unicycle_first_order_0_sphere
    start: [161.79201918214346, 180.9706136739957, -0.15862394273301916]
    goal: [144.699278782428, 6.776528408291859, -3.095576864413843]
  - type: unicycle_first_order_0_sphere
    start: [225.59323559733932, 113.68347382524006, -0.6410463229467958]
    goal: [40.91539240781618, 197.2996343893326, -2.2648063908812635]
  - type: unicycle_first_order_0_sphere
    start: [41.71657106324304, 130.10057529579467, -0.20531289525698027]
    goal: [189.69272552586935, 98.14604385386366, 1.0763654744229258]
  - type: unicycle_first_order_0_sphere
    start: [39.049091874393554, 18.955771556606084, 0.10418557578548482]
    goal: [169.70723104309397, 154.93190640299377, -1.485325918832593]
  - type: unicycle_first_order_0_sphere
    start: [10.265485423403598, 29.516114476840183, 3.018519629859175]
    goal: [203.52185076460475, 149.3851795943084, 1.4101163071178533]
  - type: unicycle_first_order_0_sphere
    start: [100.98893062495114, 209.41327538453513, -2.819803860992391]
    goal: [162.53053686902894, 160.82397459151633, 2.5966228242630978]
  - type: unicycle_first_order_0_sphere
    start: [157.44750217756328, 182.44365577101595, -2.963948316093052]
    goal: [209.81824531767404, 12.939329871766184, 1.9604107120079757]
  - type: unicycle_first_order_0_sphere
    start: [224.68253858640162, 99.69469382249454, -2.1252474417214318]
    goal: [58.24377424295637, 200.43636187044189, 0.8506574796335333]
  - type: unicycle_first_order_0_sphere
    start: [19.597001609681243, 185.8897049436192, -0.7103550918335673]
    goal: [130.05436445439756, 162.2023552268514, 1.2377944349685963]
  - type: unicycle_first_order_0_sphere
    start: [39.61976917810942, 215.6173051640887, 2.9470138029205275]
    goal: [153.6286312947491, 188.37370579146645, 0.9967112476444635]
  - type: unicycle_first_order_0_sphere
    start: [77.62190336855787, 115.16324093870656, 1.242947924848159]
    goal: [232.78793053814948, 136.9496415829288, -2.66732953693876]
  - type: unicycle_first_order_0_sphere
    start: [168.2706091340198, 155.47949036644943, 0.3400095936906391]
    goal: [26.444216078978105, 32.59502929533743, 0.8086397149707265]
  - type: unicycle_first_order_0_sphere
    start: [228.58560114687765, 23.79567704669707, -0.5177966205770912]
    goal: [115.18656279803733, 75.82773503786817, 0.7882004888196743]
  - type: unicycle_first_order_0_sphere
    start: [209.99493425033467, 103.36667243819313, 2.093410962533137]
    goal: [73.84145577224609, 151.9299465450263, 1.3439518154629724]
  - type: unicycle_first_order_0_sphere
    start: [230.74207762396176, 148.2933178981889, 0.3056445620911905]
    goal: [59.95770890479798, 196.94992787882927, 0.5149356121749875]
  - type: unicycle_first_order_0_sphere
    start: [208.5946664646163, 131.65942905413914, 1.0309387866147235]
    goal: [203.34245462067636, 33.14055052847817, 0.1656670280919066]
  - type: unicycle_first_order_0_sphere
    start: [226.07617350144906, 58.30669673219643, -2.935765911677958]
    goal: [150.01653061434442, 194.267006979218, 2.6337454333239148]
  - type: unicycle_first_order_0_sphere
    start: [144.71598532123272, 137.85731715082613, -2.008337773772479]
    goal: [47.20291610963309, 178.20523372113635, -2.6883069935696513]
  - type: unicycle_first_order_0_sphere
    start: [200.6353024330464, 199.19512907024446, -1.902360069543908]
    goal: [81.2926453910214, 3.262976758154094, 3.0011348234186714]
  - type: unicycle_first_order_0_sphere
    start: [148.38460714021204, 222.63811386913346, 0.6309683381034112]
    goal: [162.29398963292743, 6.162687316337959, 0.7138768313055768]
  - type: unicycle_first_order_0_sphere
    start: [56.500879565342316, 155.62886979639708, -2.675320259071854]
    goal: [231.35340736568486, 179.0637328149581, -1.5100803532660863]
  - type: unicycle_first_order_0_sphere
    start: [184.91627210503987, 215.54034527108888, -2.9930398992103564]
    goal: [28.05602573049653, 8.366379850459031, -0.6235121367844103]
  - type: unicycle_first_order_0_sphere
    start: [176.11677909983266, 50.011811629631325, 0.5718103237817207]
    goal: [99.65430305815126, 80.47567335885199, 0.3840116286541573]
  - type: unicycle_first_order_0_sphere
    start: [98.61935926465502, 85.42660751983819, -0.12752851387018138]
    goal: [70.32954888654213, 151.86268788261796, -0.08708579318087883]
  - type: unicycle_first_order_0_sphere
    start: [73.74422118879515, 136.58974767295135, 2.768511180555466]
    goal: [47.68590471972442, 57.36682822221086, 2.768361103293465]
  - type: unicycle_first_order_0_sphere
    start: [124.19958661996186, 155.47175891868545, -0.901023141748452]
    goal: [195.24682737219305, 43.62313864726006, -1.3507311782979183]
  - type: unicycle_first_order_0_sphere
    start: [28.886915995519555, 19.787815634117987, 1.6992475667905484]
    goal: [13.83093826028106, 212.0245203169033, 2.61198861236747]
  - type: unicycle_first_order_0_sphere
    start: [123.78860275646849, 193.20892658805184, 1.5966444088296017]
    goal: [63.41890786531875, 135.0551353855241, -2.134135614964351]
  - type: unicycle_first_order_0_sphere
    start: [64.32096028952496, 213.86457784758593, -1.089494832733589]
    goal: [212.45450321509495, 166.62703366596733, 3.0281070264166257]
  - type: unicycle_first_order_0_sphere
    start: [69.8077629629689, 176.81998210124934, -1.2094067008521685]
    goal: [0.6728883430583815, 139.73515610605384, 0.6351824494662126]
  - type: unicycle_first_order_0_sphere
    start: [231.4449955797321, 30.21330615673629, 2.348426323997475]
    goal: [228.51310659459443, 166.8322200538696, 1.7016927056313627]
  - type: unicycle_first_order_0_sphere
    start: [209.6180006718684, 87.1913346502759, -2.6891782279113796]
    goal: [120.54025639934565, 91.23846667507927, 1.955832480204399]
  - type: unicycle_first_order_0_sphere
    start: [70.83171110525181, 30.86506255356709, 3.0154780224897646]
    goal: [11.226643103399791, 163.25187563649555, 2.9892384939744003]
  - type: unicycle_first_order_0_sphere
    start: [80.41372529698637, 59.37309056916573, -0.026678702311251357]
    goal: [186.97386572676882, 159.4000013161447, -0.5746391884954254]
  - type: unicycle_first_order_0_sphere
    start: [119.0989696680076, 128.07607639756327, 1.0291256721310527]
    goal: [220.802255551501, 53.84445365336194, -0.4571337670714475]
  - type: unicycle_first_order_0_sphere
    start: [4.617367263366914, 178.62251915878437, 1.6069702889323265]
    goal: [192.9760129201269, 101.36993187572678, 0.16605553434205733]
  - type: unicycle_first_order_0_sphere
    start: [125.54190729426362, 83.46832356348817, -3.108506784059664]
    goal: [44.4436631100403, 80.96422932546777, -2.4866325615539053]
  - type: unicycle_first_order_0_sphere
    start: [34.19624963931161, 14.648769995631062, -0.6551946847310339]
    goal: [14.987780031237428, 169.4365500240863, 1.0580474261760582]
  - type: unicycle_first_order_0_sphere
    start: [102.16258884800968, 136.94891315928595, 2.780800660648051]
    goal: [78.87284609781243, 51.18358876966075, 2.971553490804424]
  - type: unicycle_first_order_0_sphere
    start: [150.95024430656272, 57.32940103648218, -2.563556169006357]
    goal: [101.65253821159698, 155.61167304931737, 0.7434842363279777]
  - type: unicycle_first_order_0_sphere
    start: [128.3502953141669, 130.84313028319363, 0.967596470446769]
    goal: [153.70907142542853, 220.0129222989116, 2.3797722305556688]
  - type: unicycle_first_order_0_sphere
    start: [57.34042960780345, 206.98272154738132, -2.859937356333372]
    goal: [72.82681497096299, 164.33585704684813, -0.6241590877249048]
  - type: unicycle_first_order_0_sphere
    start: [38.487308437107686, 128.59090107901042, -2.2631041392569493]
    goal: [184.42116758350718, 112.80186245186728, -1.906411803346857]
  - type: unicycle_first_order_0_sphere
    start: [60.930290507231554, 66.39876252893086, 3.0759067909663607]
    goal: [88.43124895226418, 183.80151727258502, -0.2391513204292286]
  - type: unicycle_first_order_0_sphere
    start: [57.962015374163364, 83.8630070604822, -0.15644030121249441]
    goal: [140.15046384216376, 138.9078646720506, 2.7690451797169704]
  - type: unicycle_first_order_0_sphere
    start: [44.83608411296797, 121.8024806643595, 2.2795155866807724]
    goal: [217.9308761052423, 152.26612257470708, 0.16073097560488891]
  - type: unicycle_first_order_0_sphere
    start: [102.4474004484045, 186.2884645949188, 2.622534996907677]
    goal: [82.72634039586164, 193.55301588481188, -0.2241657902747889]
  - type: unicycle_first_order_0_sphere
    start: [153.82908741365534, 88.01561843741815, -2.5493593903321625]
    goal: [50.11244851582367, 203.73626548177938, -0.18343349751699956]
  - type: unicycle_first_order_0_sphere
    start: [43.91431844414406, 72.58391057468252, -0.00681719916712531]
    goal: [142.19224063085676, 119.32273034917853, 0.04345890909712935]
  - type: unicycle_first_order_0_sphere
    start: [128.99426913371678, 17.85851805180235, -0.681347675546391]
    goal: [144.4027582092744, 117.67960776528427, 2.4311385609226672]
  - type: unicycle_first_order_0_sphere
    start: [86.06936636448395, 71.7960267489192, 2.9293855609811486]
    goal: [204.25642223671724, 13.779940006901512, 2.1084778909577953]
  - type: unicycle_first_order_0_sphere
    start: [102.2185894593369, 110.58688294957388, -1.9618232525828785]
    goal: [81.01227554750443, 19.51547921162723, -1.7970008956537113]
  - type: unicycle_first_order_0_sphere
    start: [128.4721904561874, 43.726968163918016, 0.10043617753367107]
    goal: [131.34399804414565, 157.00053479445887, 2.9717679555155687]
  - type: unicycle_first_order_0_sphere
    start: [74.98348703873714, 15.286679492865831, -0.4829053478846852]
    goal: [205.09674116995762, 136.73917395925318, 3.0362608961557767]
  - type: unicycle_first_order_0_sphere
    start: [133.82874451056534, 109.31672650092604, -1.611322629449316]
    goal: [99.21410087337269, 48.505117099424176, -0.5493035255612773]
  - type: unicycle_first_order_0_sphere
    start: [149.64471630761324, 32.778904353831635, 0.7819128237344439]
    goal: [224.50432886982068, 30.499141618276898, 2.5708697981594506]
  - type: unicycle_first_order_0_sphere
    start: [159.42809100234953, 193.94089032126345, 1.807821323705972]
    goal: [166.19143487586925, 163.27316095077796, 0.6389546413923566]
  - type: unicycle_first_order_0_sphere
    start: [147.14573835460635, 209.3314569095507, 0.24040818465544556]
    goal: [25.61989390853672, 219.00482239181846, -1.917074280749829]
  - type: unicycle_first_order_0_sphere
    start: [31.045430974947806, 108.59988638152107, -2.6241327934379783]
    goal: [115.56147616650222, 130.56388349540984, -0.1179091576938176]
  - type: unicycle_first_order_0_sphere
    start: [209.96646972803515, 170.15363687174545, 1.2008773096974616]
    goal: [25.065295668513205, 9.606978268065127, 2.3684922476353814]
  - type: unicycle_first_order_0_sphere
    start: [229.42181102153182, 155.24565086059465, -1.2530762808910862]
    goal: [157.00658313331596, 180.57207626448144, 0.41207499774953416]
  - type: unicycle_first_order_0_sphere
    start: [46.760775194283845, 5.962214045353165, -3.0117672058100053]
    goal: [97.97132319633816, 94.97275632681755, -2.513284135874815]
  - type: unicycle_first_order_0_sphere
    start: [156.97649264087764, 129.83384410677624, -0.4450049139410135]
    goal: [86.23613065718281, 84.68480247611805, 2.079382460693985]
  - type: unicycle_first_order_0_sphere
    start: [179.72220547990239, 53.35340035098346, -2.2561017219579727]
    goal: [198.1667416298813, 41.23332379440194, 2.149984891128044]
  - type: unicycle_first_order_0_sphere
    start: [102.97427465597191, 140.2125876046466, -1.0152914008561802]
    goal: [88.1160558161916, 119.33026805643871, -1.3282466510753244]
  - type: unicycle_first_order_0_sphere
    start: [95.85031141450116, 45.08218122916364, 0.5854566470372586]
    goal: [202.60235835968612, 90.74781311204846, -2.0651202918601514]
  - type: unicycle_first_order_0_sphere
    start: [115.17006185423851, 162.54478166383603, 2.8908352408216604]
    goal: [0.6421295902069593, 15.48476116892623, -2.8985524877322697]
  - type: unicycle_first_order_0_sphere
    start: [114.03449484502039, 51.33691401640879, -2.459343094290322]
    goal: [15.523956374469622, 192.70020213561645, -0.9829933655045915]
  - type: unicycle_first_order_0_sphere
    start: [48.338685368651106, 169.81976108840306, -3.0399271599454796]
    goal: [192.70405993583333, 28.951689602128777, -2.7456065753140075]
  - type: unicycle_first_order_0_sphere
    start: [144.74377381872011, 192.97512860043238, 1.8021329756812063]
    goal: [148.5358203598228, 166.5516542831411, 0.03147298182073932]
  - type: unicycle_first_order_0_sphere
    start: [198.06202929840558, 207.6531212696316, 2.25163764441486]
    goal: [175.52955869512698, 56.99252969842347, -2.5225444583562364]
  - type: unicycle_first_order_0_sphere
    start: [166.72593546863368, 73.16943500579515, 2.4059085071388555]
    goal: [73.20901180470335, 126.78854496427297, 0.2827963042114816]
  - type: unicycle_first_order_0_sphere
    start: [185.35078662015763, 65.89937114755962, 2.7778902448220837]
    goal: [158.59501411965303, 229.46052715477256, 0.6950311349442826]
  - type: unicycle_first_order_0_sphere
    start: [22.91288126569702, 80.71274803893904, 1.3715848527186925]
    goal: [109.66170751706328, 12.383170082109135, -2.904514283655423]
  - type: unicycle_first_order_0_sphere
    start: [167.29819200870085, 79.7085335076607, -0.6111581989354744]
    goal: [89.20155692123183, 80.65296649684653, -0.4939047025266108]
  - type: unicycle_first_order_0_sphere
    start: [12.816908842060998, 68.91104835058583, -1.9620210393154036]
    goal: [54.16068150260864, 107.96121131259251, -1.3782740512152718]
  - type: unicycle_first_order_0_sphere
    start: [176.58831169375492, 42.3792031900957, -1.5564215073546166]
    goal: [159.405814629603, 8.481502985921303, 2.532996267299052]
  - type: unicycle_first_order_0_sphere
    start: [6.827459644076758, 30.549931319408355, -1.4810739880157466]
    goal: [22.197999152955283, 201.15957096264367, 2.9407729960598825]
  - type: unicycle_first_order_0_sphere
    start: [58.083163636562105, 90.44150837950752, 0.21371895238616911]
    goal: [100.4982136219768, 198.09533502973568, 0.548359706866409]
  - type: unicycle_first_order_0_sphere
    start: [26.81320126274043, 164.67463657203584, -0.008055545826159083]
    goal: [85.44481620912642, 197.77231451647555, -1.0365928138506688]
  - type: unicycle_first_order_0_sphere
    start: [126.74156002079532, 110.52967294285534, 2.0705982244211123]
    goal: [44.91370572861027, 207.50554015618636, -2.236571575361295]
  - type: unicycle_first_order_0_sphere
    start: [165.02083758096916, 104.88942308049465, -2.8011262339680583]
    goal: [166.00907934812744, 38.22645394865678, -3.132790897877063]
  - type: unicycle_first_order_0_sphere
    start: [19.561699934100112, 1.2558581269533882, 1.4285974153274115]
    goal: [105.89921120056538, 114.79422683746863, 1.0072103777447952]
  - type: unicycle_first_order_0_sphere
    start: [126.65417503016668, 214.02894307116054, 0.5675011103447258]
    goal: [54.35147462845847, 63.32033045624367, 0.7002985016072252]
  - type: unicycle_first_order_0_sphere
    start: [232.88011153466033, 203.1018396809515, -1.514846248417796]
    goal: [99.66772818872907, 156.0326782630911, 0.5390619037564375]
  - type: unicycle_first_order_0_sphere
    start: [177.3579325654448, 26.358197462855205, -3.1162755365173425]
    goal: [190.2518562925269, 12.832909018536713, 0.49219228267569726]
  - type: unicycle_first_order_0_sphere
    start: [28.54154280515053, 146.57565552037, -1.43266186622024]
    goal: [223.64982896790124, 26.343357236116518, -1.3752134522602728]
  - type: unicycle_first_order_0_sphere
    start: [14.820963899211995, 168.88089751744948, 0.9920675549162592]
    goal: [102.93378832088675, 226.89264958684174, 0.07144398403380148]
  - type: unicycle_first_order_0_sphere
    start: [6.882434533569034, 49.45924853467246, -2.0731511090319446]
    goal: [52.42958931373794, 99.34719360744737, 0.1448955102469145]
  - type: unicycle_first_order_0_sphere
    start: [17.254571745358668, 14.243579282837961, 1.6605719969842294]
    goal: [150.80411451881378, 142.5096641374368, 0.9524189334360331]
  - type: unicycle_first_order_0_sphere
    start: [145.25820777440686, 228.3276541764273, 0.09323529397275632]
    goal: [86.81292724291393, 204.40226719503536, -2.0237946364242463]
  - type: unicycle_first_order_0_sphere
    start: [220.1716086836305, 33.535771361602734, -1.2916040418698176]
    goal: [112.48064124806992, 186.1501543675811, -0.2865805180989467]
  - type: unicycle_first_order_0_sphere
    start: [12.989651394133363, 170.6468944985151, 0.3174535449091538]
    goal: [50.283472568233556, 104.731524767185, -0.48576433315092427]
  - type: unicycle_first_order_0_sphere
    start: [125.77871426557493, 140.5336949113804, 1.8136904841102224]
    goal: [210.2727873224625, 180.412124944003, -1.9626275183916675]
  - type: unicycle_first_order_0_sphere
    start: [88.2927935301714, 229.24385168512393, 1.8351551791433653]
    goal: [22.154784972497296, 173.96850101312853, -1.082153075600886]
  - type: unicycle_first_order_0_sphere
    start: [175.07531311476114, 184.96510855224477, -0.06464890990556604]
    goal: [2.9022171979033082, 212.56487384628633, 2.0833378549005213]
  - type: unicycle_first_order_0_sphere
    start: [158.328548176842, 178.65501452950838, 1.4816900952794256]
    goal: [85.65866640376672, 148.1006209066687, -0.6452925940400358]
  - type: unicycle_first_order_0_sphere
    start: [223.1836827932919, 219.36701677105066, 2.6160493823442375]
    goal: [197.10055637049092, 187.42767785518467, -2.0218918527097416]
  - type: unicycle_first_order_0_sphere
    start: [61.4111752634914, 120.8640960262893, -1.4332489451280024]
    goal: [97.53023188434634, 206.55299785125112, -1.7988738376708826]
  - type: unicycle_first_order_0_sphere
    start: [201.94110172668437, 167.82507258621746, -0.5132500989473057]
    goal: [69.75322105075398, 102.24915317206842, -2.881642850531583]
  - type: unicycle_first_order_0_sphere
    start: [26.583704597520057, 54.74989484360195, -0.10868075514693087]
    goal: [115.90807578580292, 84.46653846292065, 1.400405245330079]
  - type: unicycle_first_order_0_sphere
    start: [214.18334776048007, 58.77505643524738, -1.7121067908388174]
    goal: [213.38391223662478, 217.36549431128708, -2.184473875989317]
  - type: unicycle_first_order_0_sphere
    start: [165.70485789570674, 14.883023662397173, 0.2083448241050565]
    goal: [110.78300802647728, 177.4898645769145, 3.0051640762240677]
  - type: unicycle_first_order_0_sphere
    start: [92.16508225189494, 108.10800984503666, 2.80613462787052]
    goal: [188.98721626220424, 126.3240618805846, -2.3861935353844363]
  - type: unicycle_first_order_0_sphere
    start: [157.5245389953745, 130.69500314546804, -1.6303110791296982]
    goal: [55.642327220401924, 143.24784971013682, 0.4341855872623053]
  - type: unicycle_first_order_0_sphere
    start: [70.60664044221544, 170.16527781891867, 2.468336150989197]
    goal: [63.01224452026579, 32.88416495926217, 0.7402430781348217]
  - type: unicycle_first_order_0_sphere
    start: [38.80403831170344, 80.43602359082526, 0.7906262731293356]
    goal: [141.6879856388299, 177.56956410574358, -0.1058988538645722]
  - type: unicycle_first_order_0_sphere
    start: [130.44339339969767, 136.09469905903126, -1.8174478854141662]
    goal: [100.19191284584305, 212.24468022301858, 0.7501713534468144]
  - type: unicycle_first_order_0_sphere
    start: [214.85114302911308, 117.97204139256198, 2.929394282214864]
    goal: [204.58410885207695, 220.8272016207171, -1.9721225496691088]
  - type: unicycle_first_order_0_sphere
    start: [123.52912623363335, 161.7490546239615, -2.1213384021213244]
    goal: [173.17930957505618, 217.10134302744328, -2.714957196156004]
  - type: unicycle_first_order_0_sphere
    start: [61.45842832025505, 78.60065341020169, -2.830474544325648]
    goal: [18.066552539790475, 49.60871019046548, -1.1387205608697197]
  - type: unicycle_first_order_0_sphere
    start: [143.32850072450375, 154.91031226529174, 0.9857747829271872]
    goal: [141.33499049515234, 70.17888791337863, 0.034371313765865]
  - type: unicycle_first_order_0_sphere
    start: [89.80404061549538, 209.00253400699285, -1.7002643701220321]
    goal: [29.271098777293144, 219.0571841041763, 2.7559838317235874]
  - type: unicycle_first_order_0_sphere
    start: [143.4563746111865, 98.81545168903196, -1.3462726380424979]
    goal: [84.44306867838357, 217.70757525458893, -1.8488432001589934]
  - type: unicycle_first_order_0_sphere
    start: [24.674000590977226, 116.51750225311743, -1.442227013252839]
    goal: [128.62734119931577, 40.543849800979565, 1.9074118775504436]
  - type: unicycle_first_order_0_sphere
    start: [115.2516912895407, 157.22485702941228, -1.017267660694558]
    goal: [31.64558556551273, 62.65355863302779, -1.396634229733473]
  - type: unicycle_first_order_0_sphere
    start: [154.42679312831547, 21.222721134139682, -2.929714921019755]
    goal: [15.591948843659255, 104.86430902728651, -2.5875693422752106]
  - type: unicycle_first_order_0_sphere
    start: [118.09596684414636, 65.40331368406032, -2.3433517347580857]
    goal: [207.0182843266525, 121.01077706874615, 0.07358041722449604]
  - type: unicycle_first_order_0_sphere
    start: [63.79295942160439, 147.55234137279467, 2.461070298895107]
    goal: [65.91103402835155, 78.73264557684794, -2.015322379669713]
  - type: unicycle_first_order_0_sphere
    start: [156.46160574828238, 83.28293016968277, -2.4203004524567913]
    goal: [84.48576835762712, 63.653759802247954, -0.2725044720917644]
  - type: unicycle_first_order_0_sphere
    start: [124.31194122311929, 93.6510355788297, 2.8544384288231743]
    goal: [182.80290553510548, 161.89136177854033, 1.5189386637911086]
  - type: unicycle_first_order_0_sphere
    start: [88.84295540814848, 160.57228459654596, 2.661364813604844]
    goal: [40.372579613022644, 131.60718655591998, -2.521320038876218]
  - type: unicycle_first_order_0_sphere
    start: [175.28686380946985, 73.48723290196489, 1.2241887589592872]
    goal: [42.60071989029375, 182.82512518312586, 0.4224047144112779]
  - type: unicycle_first_order_0_sphere
    start: [78.47696088753348, 34.90193815458372, -2.5207063355707127]
    goal: [73.52984656167615, 48.69178626343827, 0.5683789683424663]
  - type: unicycle_first_order_0_sphere
    start: [200.81699649417905, 215.4575423377863, 0.988047641318289]
    goal: [69.44243701937624, 193.48217808062657, 3.0596536480437226]
  - type: unicycle_first_order_0_sphere
    start: [45.701794868574524, 154.8309411796496, -2.2210509696859]
    goal: [135.88422657410877, 69.35186023047058, 0.5089741785376374]
  - type: unicycle_first_order_0_sphere
    start: [82.48322709317011, 63.92917798539018, -1.8502916966612906]
    goal: [204.73371859351474, 92.70585514012589, -1.9531021716241206]
  - type: unicycle_first_order_0_sphere
    start: [62.028904897573995, 56.74050732757912, -1.0796492351676683]
    goal: [106.77963908131191, 72.49176479012024, 0.9112380387306755]
  - type: unicycle_first_order_0_sphere
    start: [208.43896357842965, 99.5313324175832, -1.718872987078252]
    goal: [172.29711965480004, 229.08986236405897, -0.7397507866223876]
  - type: unicycle_first_order_0_sphere
    start: [140.04725390164404, 67.56153672272191, 1.3808320504911373]
    goal: [96.24046988187546, 215.6296270259168, 2.61752091870871]
  - type: unicycle_first_order_0_sphere
    start: [10.150761315908403, 53.3034431541892, -0.7369912349806329]
    goal: [18.42384512381724, 22.75422198762473, 0.2590107767724419]
  - type: unicycle_first_order_0_sphere
    start: [221.2069209146676, 184.27200189729191, -0.8306314775743084]
    goal: [153.61359402366895, 131.38191845825054, 0.1696848261044055]
  - type: unicycle_first_order_0_sphere
    start: [128.48332369232966, 67.47815614413902, 0.3202246448339512]
    goal: [224.67993510109918, 78.30055743357272, 1.180670504384393]
  - type: unicycle_first_order_0_sphere
    start: [202.62379524384733, 148.7313222179292, -3.086874288562727]
    goal: [8.816732541276469, 37.95654213678107, -1.6189484378218097]
  - type: unicycle_first_order_0_sphere
    start: [131.46598195655625, 1.2647221645039015, 0.01462233087428677]
    goal: [138.51560711746893, 166.345684770838, 1.3059945309312493]
  - type: unicycle_first_order_0_sphere
    start: [64.40170970552693, 160.4674266768866, -0.49386962065820983]
    goal: [68.58435488518894, 232.06280611201103, 1.4558839837950188]
  - type: unicycle_first_order_0_sphere
    start: [211.4070772841923, 206.31270223409257, -0.4931787118344637]
    goal: [146.35129360875638, 231.4434588399843, 2.1086271958685137]
  - type: unicycle_first_order_0_sphere
    start: [41.99195702585858, 14.16641767801324, 0.13190384410231504]
    goal: [207.77416038742257, 195.57500588356513, -2.2583150236931244]
  - type: unicycle_first_order_0_sphere
    start: [198.1351160867587, 21.24415626042856, -0.42422842549055506]
    goal: [155.81669007605547, 80.3843105716486, -1.0585461522747774]
