environment:
  min: [0, 0]
  max: [233.75, 233.75]
  obstacles:
    - type: box
      center: [166.79, 67.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.23, 171.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.12, 2.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [56.98, 77.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.18, 161.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [142.02, 116.96]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.3, 72.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.3, 156.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.2, 166.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.29, 97]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.04, 32.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.39, 42.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.45, 17.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.84, 161.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.27, 181.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.49, 181.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.24, 221.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.64, 111.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.04, 122]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.31, 22.12]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.54, 32.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.36, 126.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.81, 72.07]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.1, 201.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.16, 226.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.16, 52.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.09, 141.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.81, 216.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.99, 181.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.16, 76.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.68, 216.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.2, 91.9]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.91, 102.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.76, 42.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.46, 136.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.44, 101.89]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.55, 106.7]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.86, 226.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.88, 52.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.8, 121.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.13, 191.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.69, 87.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.53, 22.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.23, 126.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.4, 221.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.33, 77.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.29, 101.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.63, 117.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.59, 122.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.72, 206.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.32, 2.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.74, 231.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.42, 61.89]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.45, 72.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.63, 57.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [117.04, 17.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.32, 181.63]
      size: [2.999014, 2.999014]
    - type: box
      center: [66.89, 131.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.87, 181.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.2, 87.12]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.9, 141.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.24, 201.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.76, 12.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.56, 82.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.68, 226.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.41, 166.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.42, 82.03]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.72, 121.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.43, 221.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.3, 106.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.85, 141.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.37, 201.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.24, 76.89]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.75, 126.76]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.34, 47.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.49, 196.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.41, 151.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.45, 176.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.49, 181.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.38, 196.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.36, 37.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.15, 71.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.66, 111.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.05, 166.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.13, 91.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.04, 156.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [117.01, 231.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.28, 186.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.57, 141.77]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.61, 86.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.44, 121.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.79, 32.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.66, 141.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.96, 147]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.19, 216.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.08, 2.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.91, 196.59]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.91, 186.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.04, 32.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.16, 216.49]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.48, 17.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.8, 12.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.3, 122]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.7, 47.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.52, 32.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.37, 12.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.3, 91.9]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.6, 47.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.59, 86.79]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.14, 216.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.53, 17.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.37, 77.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.21, 201.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.25, 201.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.22, 166.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.79, 121.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.93, 166.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.15, 67.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [142.02, 47.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.84, 191.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.29, 67.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.31, 171.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.57, 191.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.73, 127.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.39, 196.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.71, 146.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.87, 62.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.41, 201.2]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.59, 226.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.4, 12.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.4, 12.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.79, 47.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.46, 206.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.03, 12.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.4, 96.92]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.25, 156.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.7, 27.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.13, 87.03]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.95, 221.38]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.61, 76.85]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.54, 72.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.53, 37.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.16, 181.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.06, 201.63]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.42, 121.88]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.35, 37.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.31, 62.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.07, 56.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.38, 81.99]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.01, 22.59]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.79, 112]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.69, 37.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.67, 76.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.55, 32.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.14, 231.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.7, 7.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [132, 206.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.32, 42.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.62, 136.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.37, 71.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.37, 52.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.4, 71.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.34, 226.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.96, 12.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.44, 62.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.55, 121.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.77, 97.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [61.98, 32.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.24, 77.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.04, 206.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [76.85, 191.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.3, 52.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.38, 7.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.64, 216.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.45, 151.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.01, 42.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.54, 97.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.57, 136.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.24, 206.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.08, 117.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.63, 121.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [71.98, 17.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.87, 161.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.49, 136.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.41, 161.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.87, 121.7]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.9, 221.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.27, 211.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.06, 12.22]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.42, 191.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.59, 211.59]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.33, 17.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.81, 126.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.02, 106.85]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.83, 116.76]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.35, 87.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [87.19, 171.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.08, 22.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.51, 206.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.47, 12.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.12, 96.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.29, 37.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.6, 96.83]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.54, 141.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.44, 226.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.2, 151.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.01, 12.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.86, 42.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.79, 231.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.76, 102.12]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.4, 91.92]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.35, 81.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.61, 2.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.9, 111.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.26, 12.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.57, 191.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.34, 136.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.85, 186.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.59, 7.72]
      size: [2.999014, 2.999014]
    - type: box
      center: [127.06, 111.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.51, 62.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.24, 146.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.7, 131.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.26, 91.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.32, 87.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.4, 72.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.88, 96.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.15, 206.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [56.92, 102.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.39, 206.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.29, 171.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.15, 146.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.61, 47.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.99, 191.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [76.9, 62.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.68, 91.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [117.15, 156.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.53, 166.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.48, 17.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.02, 206.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.86, 201.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.11, 42.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.69, 22.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.65, 27.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.62, 97.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.66, 136.63]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.07, 47.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.17, 67.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.15, 141.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.35, 52.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.66, 7.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.38, 82.04]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.11, 17.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.47, 97.06]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.9, 151.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.59, 181.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.32, 7.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.64, 42.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.09, 42.54]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.15, 37.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.12, 52.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.98, 196.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.9, 166.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.23, 221.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.83, 171.8]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.97, 17.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.33, 87.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.57, 52.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.39, 51.96]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.38, 131.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.3, 226.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.37, 201.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.5, 206.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.59, 37.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.67, 171.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.49, 101.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.23, 81.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.57, 181.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.62, 62.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [122, 32.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.27, 146.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.62, 72.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [72.05, 186.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.57, 72.2]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.57, 166.8]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.56, 131.96]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.89, 92.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.28, 201.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.35, 176.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.45, 17.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.46, 96.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.28, 171.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.68, 221.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.53, 151.94]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.16, 12.51]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.18, 146.76]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.48, 72.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.45, 27.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.21, 196.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.85, 47.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.02, 226.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.94, 221.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [56.98, 221.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.71, 196.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.43, 112.07]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.52, 116.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.24, 52.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.07, 191.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.03, 171.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.32, 196.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.71, 47.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.54, 181.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.18, 211.59]
      size: [2.999014, 2.999014]
    - type: box
      center: [76.87, 112.11]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.86, 201.34]
      size: [2.999014, 2.999014]
    - type: box
      center: [47.08, 2.62]
      size: [2.999014, 2.999014]
    - type: box
      center: [66.93, 161.62]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.15, 166.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.34, 97.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.85, 156.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.94, 17.58]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.11, 47.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.3, 166.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.47, 121.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.43, 211.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.47, 27.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.32, 67.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.74, 151.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.53, 72.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.47, 116.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.39, 126.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.74, 221.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.99, 52.18]
      size: [2.999014, 2.999014]
    - type: box
      center: [142.01, 221.12]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.11, 111.79]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.66, 127.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.61, 221.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [127.03, 201.63]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.49, 211.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.09, 131.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.24, 91.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [106.89, 72.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.05, 141.62]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.2, 181.65]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.02, 161.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.31, 131.8]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.54, 96.81]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.49, 146.59]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.34, 17.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.53, 146.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.14, 211.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [112.08, 12.55]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.86, 32.04]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.91, 156.76]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.73, 141.83]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.94, 186.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [91.82, 76.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [126.63, 107]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.6, 161.7]
      size: [2.999014, 2.999014]
    - type: box
      center: [71.86, 27.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.77, 32.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.5, 151.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.43, 56.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.37, 42.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [66.91, 176.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.41, 81.95]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.98, 62.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [186.67, 221.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.42, 42.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.51, 37.43]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.59, 146.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.28, 181.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.55, 221.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.46, 67.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.29, 102.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.76, 97]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.6, 116.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.54, 151.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.36, 76.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.48, 32.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.67, 216.61]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.4, 136.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.41, 151.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.79, 191.26]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.95, 27.3]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.87, 156.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.14, 92.03]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.58, 181.6]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.68, 196.46]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.49, 226.32]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.9, 196.25]
      size: [2.999014, 2.999014]
    - type: box
      center: [76.95, 116.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.52, 127.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.92, 12.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.84, 7.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.34, 67.09]
      size: [2.999014, 2.999014]
    - type: box
      center: [82.29, 47.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.58, 91.82]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.81, 141.5]
      size: [2.999014, 2.999014]
    - type: box
      center: [76.94, 206.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.26, 166.85]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.1, 27.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.27, 171.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.29, 176.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [216.18, 92.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.55, 76.91]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.65, 17.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [201.21, 121.74]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.21, 196.71]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.65, 191.33]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.27, 62.13]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.71, 27.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.45, 12.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.18, 32.42]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.62, 107.02]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.2, 206.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.03, 226.19]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.37, 17.53]
      size: [2.999014, 2.999014]
    - type: box
      center: [86.98, 146.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.07, 151.68]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.69, 22.41]
      size: [2.999014, 2.999014]
    - type: box
      center: [131.59, 231.44]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.6, 76.87]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.17, 32.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [62.36, 52.36]
      size: [2.999014, 2.999014]
    - type: box
      center: [151.6, 91.89]
      size: [2.999014, 2.999014]
    - type: box
      center: [102.16, 22.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [97.17, 71.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [111.91, 101.84]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.61, 107.01]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.63, 86.86]
      size: [2.999014, 2.999014]
    - type: box
      center: [122.11, 52.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.48, 211.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.54, 121.63]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.78, 186.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [7.6, 77.24]
      size: [2.999014, 2.999014]
    - type: box
      center: [156.8, 102.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [61.96, 211.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [76.84, 131.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.44, 136.76]
      size: [2.999014, 2.999014]
    - type: box
      center: [116.77, 191.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [37.25, 22.12]
      size: [2.999014, 2.999014]
    - type: box
      center: [136.82, 81.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [2.61, 2.47]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.42, 126.85]
      size: [2.999014, 2.999014]
    - type: box
      center: [27.16, 47.27]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.62, 96.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [52.03, 211.14]
      size: [2.999014, 2.999014]
    - type: box
      center: [107.02, 92.08]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.61, 2.4]
      size: [2.999014, 2.999014]
    - type: box
      center: [146.68, 171.39]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.53, 146.83]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.3, 131.75]
      size: [2.999014, 2.999014]
    - type: box
      center: [226.48, 231.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [176.81, 62.31]
      size: [2.999014, 2.999014]
    - type: box
      center: [101.76, 47.28]
      size: [2.999014, 2.999014]
    - type: box
      center: [231.4, 181.57]
      size: [2.999014, 2.999014]
    - type: box
      center: [42.21, 176.56]
      size: [2.999014, 2.999014]
    - type: box
      center: [22.16, 56.97]
      size: [2.999014, 2.999014]
    - type: box
      center: [61.96, 7.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.55, 47.23]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.55, 191.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [121.91, 127.07]
      size: [2.999014, 2.999014]
    - type: box
      center: [166.41, 17.29]
      size: [2.999014, 2.999014]
    - type: box
      center: [142.01, 201.69]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.56, 136.73]
      size: [2.999014, 2.999014]
    - type: box
      center: [17.53, 191.45]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.64, 106.93]
      size: [2.999014, 2.999014]
    - type: box
      center: [12.36, 17.37]
      size: [2.999014, 2.999014]
    - type: box
      center: [141.89, 62.06]
      size: [2.999014, 2.999014]
    - type: box
      center: [181.59, 206.64]
      size: [2.999014, 2.999014]
    - type: box
      center: [191.48, 206.63]
      size: [2.999014, 2.999014]
    - type: box
      center: [96.75, 52.15]
      size: [2.999014, 2.999014]
    - type: box
      center: [161.89, 136.98]
      size: [2.999014, 2.999014]
    - type: box
      center: [211.54, 216.1]
      size: [2.999014, 2.999014]
    - type: box
      center: [92.05, 226.21]
      size: [2.999014, 2.999014]
    - type: box
      center: [196.57, 52.17]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.39, 176.66]
      size: [2.999014, 2.999014]
    - type: box
      center: [206.54, 186.67]
      size: [2.999014, 2.999014]
    - type: box
      center: [57.14, 57.16]
      size: [2.999014, 2.999014]
    - type: box
      center: [67.35, 146.52]
      size: [2.999014, 2.999014]
    - type: box
      center: [77.37, 17.48]
      size: [2.999014, 2.999014]
    - type: box
      center: [32.53, 62.06]
      size: [2.999014, 2.999014]
    - type: box
      center: [171.86, 176.35]
      size: [2.999014, 2.999014]
    - type: box
      center: [221.6, 126.78]
      size: [2.999014, 2.999014]
    - type: box
      center: [81.84, 126.75]
      size: [2.999014, 2.999014]
robots:
  - type: unicycle_first_order_0_sphere
    start: [113.91886291068911, 94.63008021014178, -1.0595447203347677]
    goal: [53.08483965027716, 123.3397774785852, 1.4408428543218346]
  - type: unicycle_first_order_0_sphere
    start: [13.684686786032055, 117.29312033485536, -0.9499670889988803]
    goal: [229.33225164375867, 111.3428122498635, -2.0956106607558205]
  - type: unicycle_first_order_0_sphere
    start: [194.62122541387185, 187.8610178236192, -1.2635295194751786]
    goal: [51.33076331619289, 52.426367732855375, 1.0618738891790525]
  - type: unicycle_first_order_0_sphere
    start: [88.37900888762664, 71.71361296900477, 2.83944316102884]
    goal: [110.04665281661384, 138.57811390224262, -2.340656178200767]
  - type: unicycle_first_order_0_sphere
    start: [194.4224420309023, 89.95507821200052, 0.4141383307171913]
    goal: [166.87443236472168, 154.80412081763927, 2.5375640781425925]
  - type: unicycle_first_order_0_sphere
    start: [27.09700378624797, 133.74530071767316, 1.009045495200506]
    goal: [13.866238760007985, 89.2664077331481, -1.2888170719662404]
  - type: unicycle_first_order_0_sphere
    start: [195.161407039225, 163.33585504685013, 2.5264345272628503]
    goal: [69.5584566442914, 222.08988261743536, -0.6345115666024124]
  - type: unicycle_first_order_0_sphere
    start: [88.81328018164177, 200.98465564482336, 2.768832843749472]
    goal: [93.25550536792781, 186.1900355092689, -2.8781358390374563]
  - type: unicycle_first_order_0_sphere
    start: [201.83501798581804, 53.142944948777924, -1.898445771400847]
    goal: [186.2792314612005, 32.487151827018444, -2.7777365021192777]
  - type: unicycle_first_order_0_sphere
    start: [109.6091368291969, 222.90917875420706, 1.693653098892157]
    goal: [190.02957333321973, 168.7744854281991, 1.6044082608621464]
  - type: unicycle_first_order_0_sphere
    start: [83.91883204068255, 215.81654837198818, 3.065706751146398]
    goal: [38.87625734592238, 172.20349895416922, 0.897843762559849]
  - type: unicycle_first_order_0_sphere
    start: [167.34073268826418, 55.760266837754564, 0.21875712209019715]
    goal: [118.8244088156667, 38.34418740664812, -1.6095565288718632]
  - type: unicycle_first_order_0_sphere
    start: [64.2849505921856, 224.5949546648343, 1.997002102264787]
    goal: [29.45069855376494, 145.4249699070157, -2.0171653149619333]
  - type: unicycle_first_order_0_sphere
    start: [92.17975854322074, 180.39037144369027, -2.295757658393217]
    goal: [177.0927970974162, 57.56973955267435, -0.6514564753937564]
  - type: unicycle_first_order_0_sphere
    start: [24.39260028940391, 148.5355894878266, 0.008202462142307354]
    goal: [216.38163604055336, 51.99487290429767, -0.01032505509018078]
  - type: unicycle_first_order_0_sphere
    start: [200.48207029523886, 16.660619917308903, 3.0720068284586644]
    goal: [106.46198825499015, 53.20690741091704, -0.4852790565396541]
  - type: unicycle_first_order_0_sphere
    start: [44.038615035001165, 162.60481685444344, 1.9442773335757622]
    goal: [112.94916379818089, 224.2574855504983, 1.8818145333252376]
  - type: unicycle_first_order_0_sphere
    start: [201.7816414956809, 169.26464380158822, -2.0644868623923207]
    goal: [180.78456528721514, 101.33889234774851, -2.048054391025259]
  - type: unicycle_first_order_0_sphere
    start: [211.93634642471764, 230.76563807507043, 1.7254124816593137]
    goal: [97.12897630105097, 0.7053248791189684, -0.42474229215756454]
  - type: unicycle_first_order_0_sphere
    start: [101.19857955770755, 77.81361127133687, 0.32397775654171523]
    goal: [31.41272799488267, 79.62334612227777, -3.0750145440479746]
  - type: unicycle_first_order_0_sphere
    start: [171.80717601405738, 178.5200892513768, -0.5347861666720584]
    goal: [102.40005408573784, 12.436506090264999, -2.4031252879794653]
  - type: unicycle_first_order_0_sphere
    start: [122.34350017832926, 178.22447469677994, 0.123140772632508]
    goal: [111.19355460731052, 44.6911123803466, -0.11987763137544283]
  - type: unicycle_first_order_0_sphere
    start: [130.40992352900878, 140.5693601168681, -1.3069597470739627]
    goal: [152.7462423075743, 41.2083850987811, -2.9122755294123874]
  - type: unicycle_first_order_0_sphere
    start: [59.96030230000948, 175.5867630968911, 1.918028113475736]
    goal: [35.4366617116991, 91.28927053589842, -1.299693772859718]
  - type: unicycle_first_order_0_sphere
    start: [74.74008364840967, 62.14973299131985, -1.9866184615548652]
    goal: [79.9039813879317, 205.5862147438535, 1.8975389145242705]
  - type: unicycle_first_order_0_sphere
    start: [87.57148826224872, 88.84259948958878, -0.7860562154858237]
    goal: [194.0451196106771, 141.94249532825467, 1.2770558866473403]
  - type: unicycle_first_order_0_sphere
    start: [117.08424356453469, 124.80161592902117, -1.0837223521214283]
    goal: [231.84105219490885, 136.16454434185266, 2.3805991864386336]
  - type: unicycle_first_order_0_sphere
    start: [195.21634880304865, 55.334463235546366, 0.9369863962240004]
    goal: [1.802661856860447, 118.49001286829522, -2.4391782055854923]
  - type: unicycle_first_order_0_sphere
    start: [121.7058938729223, 88.07607054139737, 1.0967757474510824]
    goal: [137.2058332269116, 42.682318833090385, -0.2742432572298594]
  - type: unicycle_first_order_0_sphere
    start: [64.77436112273907, 162.88287041069478, 0.24414114913520235]
    goal: [189.03119196602802, 179.64271660033953, 1.1101584500590915]
  - type: unicycle_first_order_0_sphere
    start: [44.00899320697144, 41.06829798317236, 0.7583725651579605]
    goal: [212.85674039373174, 116.86511853732803, -1.3694524531353836]
  - type: unicycle_first_order_0_sphere
    start: [115.24592908201974, 65.0392967524739, -2.488683588284]
    goal: [132.73439595579572, 103.57432131014491, -2.2838659587321746]
  - type: unicycle_first_order_0_sphere
    start: [217.88809388824708, 193.2663279798446, 1.440827467423273]
    goal: [214.46330588763738, 209.2867298957704, 0.35341321497011746]
  - type: unicycle_first_order_0_sphere
    start: [107.03893597472953, 4.332591857927931, 1.3276661601212538]
    goal: [142.19396040098925, 127.7209743338746, 2.953717775038691]
  - type: unicycle_first_order_0_sphere
    start: [128.01126649396943, 159.31843649966177, -0.17427755133336875]
    goal: [29.50192665936062, 219.22195812541275, -2.2432260563514634]
  - type: unicycle_first_order_0_sphere
    start: [204.3927009315729, 163.2464475405635, 0.3909375142289968]
    goal: [92.80757457759859, 27.32749126466285, -1.2755022155543791]
  - type: unicycle_first_order_0_sphere
    start: [105.29491259071735, 107.07123313374878, 0.8206517723972016]
    goal: [34.94312342646144, 171.88353764191896, -2.298133937681223]
  - type: unicycle_first_order_0_sphere
    start: [219.19295807030988, 181.94045112699666, -1.9883842912792362]
    goal: [176.95421380720273, 203.7333687349113, -3.0648893124631535]
  - type: unicycle_first_order_0_sphere
    start: [100.53791922574031, 113.84025137344918, 2.2323699412815525]
    goal: [5.541592242866492, 86.06029538114535, 2.6762633673058316]
  - type: unicycle_first_order_0_sphere
    start: [116.16484566775544, 82.3473107967237, -2.884098468664249]
    goal: [136.83362289096178, 151.63172144694667, -1.7528612357618047]
  - type: unicycle_first_order_0_sphere
    start: [87.92055663871847, 44.13261840651241, -2.1636069658779284]
    goal: [87.29858381138861, 106.90665460383626, -2.953746343408692]
  - type: unicycle_first_order_0_sphere
    start: [207.01404119794853, 99.63988530957931, 0.16627215034204745]
    goal: [118.86342798410882, 90.94507178561379, -0.7837676225721713]
  - type: unicycle_first_order_0_sphere
    start: [68.3659209375019, 123.06055409428679, -0.3745338796510298]
    goal: [198.82492328389029, 150.4475589682813, -0.28839074721717095]
  - type: unicycle_first_order_0_sphere
    start: [133.8043893818109, 119.00813541594363, -0.4711933904954311]
    goal: [153.7632442441917, 89.25050980468586, 0.7893710049454006]
  - type: unicycle_first_order_0_sphere
    start: [43.68868846492046, 132.03548549699502, -0.3935365215557316]
    goal: [34.32672447021286, 14.066143996588064, -0.3283145359953239]
  - type: unicycle_first_order_0_sphere
    start: [190.55167160751182, 141.6165468156943, 2.215730943672348]
    goal: [105.64378588546937, 200.5013244343517, -0.48744531212964004]
  - type: unicycle_first_order_0_sphere
    start: [125.60785010859844, 227.79810878143618, 1.7056310854578909]
    goal: [103.23212162332986, 66.15676713036245, -2.952270836195753]
  - type: unicycle_first_order_0_sphere
    start: [30.791866385465557, 119.53331520386189, -1.7567466002883747]
    goal: [34.7691832531111, 33.48256368209403, 2.1685950682556214]
  - type: unicycle_first_order_0_sphere
    start: [108.07842119835956, 170.19945809199498, -0.2292031686052418]
    goal: [71.52057642553437, 104.89979492493744, 1.1755079772904233]
  - type: unicycle_first_order_0_sphere
    start: [153.35182723479357, 49.34028686279304, 0.6698285717492105]
    goal: [152.66678368768035, 71.27254559949455, -0.04716208148300094]
  - type: unicycle_first_order_0_sphere
    start: [155.93207709788626, 21.54117384713569, 0.005743408456501786]
    goal: [94.8927186448034, 231.34571421623798, 0.851152158846844]
  - type: unicycle_first_order_0_sphere
    start: [10.457844798786795, 90.61373297591142, -2.7073012765992726]
    goal: [217.25520617312807, 28.2786339884852, -1.0599406605828094]
  - type: unicycle_first_order_0_sphere
    start: [128.29913813650643, 76.36429539298989, -2.5141435339841323]
    goal: [80.03209653466165, 184.50622188576517, -2.042111983864996]
  - type: unicycle_first_order_0_sphere
    start: [17.409489118447794, 9.066939526499619, 1.7181985799346888]
    goal: [96.38745356128574, 186.10616917323952, 0.39646190156638417]
  - type: unicycle_first_order_0_sphere
    start: [149.66467540278515, 98.92845919492676, -0.7819496149136125]
    goal: [224.25115777394825, 125.45886001393434, -2.147971375070209]
  - type: unicycle_first_order_0_sphere
    start: [78.61572485302366, 159.2393082919484, 2.2022700807712505]
    goal: [166.44774174044255, 36.854020244552714, -0.624498034978545]
  - type: unicycle_first_order_0_sphere
    start: [163.20731045941588, 87.80494279159772, -2.324281121839567]
    goal: [114.27915005482977, 26.383060575409306, -1.9697468934955493]
  - type: unicycle_first_order_0_sphere
    start: [11.861785131930139, 105.54225727897744, -2.022033912064662]
    goal: [101.00890491728181, 32.81112853318542, 1.279131441090101]
  - type: unicycle_first_order_0_sphere
    start: [198.8929814840703, 44.86327672448166, -2.1563094774983256]
    goal: [218.72287458567342, 7.053465475302048, 0.3809838506206895]
  - type: unicycle_first_order_0_sphere
    start: [6.938461952177226, 132.4096046027012, 0.621737476131381]
    goal: [13.908100426988208, 166.18488497922715, -2.481935913684482]
  - type: unicycle_first_order_0_sphere
    start: [156.60941216992856, 143.16373946551042, 0.33558660161718024]
    goal: [5.38899189323765, 217.25152402813617, 0.789107970806949]
  - type: unicycle_first_order_0_sphere
    start: [196.03078616867415, 79.86469426242971, 0.666839110073493]
    goal: [59.54231000516911, 223.53284540570323, 2.612579480736864]
  - type: unicycle_first_order_0_sphere
    start: [143.09062521377882, 136.06283322870877, -2.1196349097531724]
    goal: [143.21559178981954, 57.795567873917825, -1.8406020584885836]
  - type: unicycle_first_order_0_sphere
    start: [56.4795480038422, 50.27619769470474, -0.0076913716048534475]
    goal: [167.75464652436992, 155.19250701367213, 2.099845141127415]
  - type: unicycle_first_order_0_sphere
    start: [180.05716143908768, 113.04207768948692, 0.2769704545202232]
    goal: [205.10030666240695, 33.44867981404556, -0.2303025495784179]
  - type: unicycle_first_order_0_sphere
    start: [111.24101878656289, 198.3039628400847, -1.3602699594909742]
    goal: [157.7274825809193, 210.46534534956717, 2.296996983559194]
  - type: unicycle_first_order_0_sphere
    start: [119.90608611948448, 139.831719635907, 1.5448761127441877]
    goal: [197.4105633234597, 197.87470775542383, -2.809774470678314]
  - type: unicycle_first_order_0_sphere
    start: [201.18156163705203, 196.18027666511503, 2.77381775828829]
    goal: [24.09352360307569, 200.30607261089224, -2.6528002398227817]
  - type: unicycle_first_order_0_sphere
    start: [64.19566870363407, 176.44641303538708, 1.1482335490786921]
    goal: [159.08120763173304, 163.9326104323732, -0.199801721694016]
  - type: unicycle_first_order_0_sphere
    start: [214.46648370307025, 226.25042440483435, 0.8564400615138097]
    goal: [219.6392065404886, 30.299086737183355, 0.48235134463245455]
  - type: unicycle_first_order_0_sphere
    start: [130.33149873713165, 199.56603731917608, 0.409923695522564]
    goal: [140.59876097246004, 194.3055511786629, -1.7017827281546904]
  - type: unicycle_first_order_0_sphere
    start: [173.9696520516874, 65.09960653909289, 0.33625724497106324]
    goal: [56.039567433408195, 202.98110796018122, -1.8725087742351207]
  - type: unicycle_first_order_0_sphere
    start: [156.71354224914666, 58.464473390040645, 1.3212425997756894]
    goal: [73.2625233126564, 129.17031930226403, 1.2410866980330466]
  - type: unicycle_first_order_0_sphere
    start: [60.63427562360702, 111.33500542471967, 0.9889546825989974]
    goal: [207.84658011039636, 105.75841734419802, -0.27407854977451773]
  - type: unicycle_first_order_0_sphere
    start: [80.30710567467843, 203.54004431666738, 0.800190336748742]
    goal: [206.84305210321187, 22.414337501861798, -1.4009800400847945]
  - type: unicycle_first_order_0_sphere
    start: [24.398964775662098, 54.84747910465248, -1.8461657808753558]
    goal: [173.6854726855649, 121.99916667043313, 2.4964920374910253]
  - type: unicycle_first_order_0_sphere
    start: [68.62142879631985, 136.00764675821063, 2.7507483809571625]
    goal: [148.3079249891506, 96.8420562763017, 1.97819551561183]
  - type: unicycle_first_order_0_sphere
    start: [177.38343641076503, 165.71299474907636, -0.3039181508359481]
    goal: [215.944040119706, 201.8468253549131, -2.9136391295174664]
  - type: unicycle_first_order_0_sphere
    start: [58.24310821681134, 140.15187734745209, 1.4716863839309662]
    goal: [19.262333543641358, 18.494695499929456, -0.16593648113135728]
  - type: unicycle_first_order_0_sphere
    start: [113.67338389588694, 32.583485603187064, -1.2807386186153664]
    goal: [167.5158114405913, 81.9841177971807, 2.24163537372291]
  - type: unicycle_first_order_0_sphere
    start: [193.58860717266612, 12.695217340257397, -1.3986479959848017]
    goal: [30.646933762002963, 118.07156755393774, -0.7571440387357038]
  - type: unicycle_first_order_0_sphere
    start: [1.1137090282673558, 184.60200653359163, -1.1350741111049794]
    goal: [167.98337905545972, 160.87283241086126, -3.033912923385845]
  - type: unicycle_first_order_0_sphere
    start: [225.3699163298844, 25.876161702241873, 2.3257962080489554]
    goal: [147.56239295805625, 54.706106694249485, -2.539991608676851]
  - type: unicycle_first_order_0_sphere
    start: [57.348262589247895, 54.462551072508326, -2.81919761977468]
    goal: [131.53109634204043, 41.551289875454714, -1.6245580019692039]
  - type: unicycle_first_order_0_sphere
    start: [153.14111874681322, 185.70768318445542, -1.9525198608896794]
    goal: [230.38863065040007, 164.79543712164806, 1.9478109622397541]
  - type: unicycle_first_order_0_sphere
    start: [155.85560098129855, 63.651869813252354, -2.2131591112858926]
    goal: [207.84866778678753, 67.12269538913493, 0.14662323866957827]
  - type: unicycle_first_order_0_sphere
    start: [70.65392849649527, 160.5391647822551, 2.527279032144265]
    goal: [218.63380868410087, 164.65048545855348, 1.553498032893195]
  - type: unicycle_first_order_0_sphere
    start: [12.901998334133815, 158.786254808572, -2.2047946983240716]
    goal: [184.26235103505743, 206.05820642119738, 3.0670649781743506]
  - type: unicycle_first_order_0_sphere
    start: [10.07917665407894, 183.03356340062473, -0.44845818692938666]
    goal: [59.42712062097243, 201.66708890552962, -3.0737366855483317]
  - type: unicycle_first_order_0_sphere
    start: [140.43363978314565, 145.59927366561348, 0.8292019176780521]
    goal: [5.4456992530853965, 146.92764433714063, 0.20091626837207865]
  - type: unicycle_first_order_0_sphere
    start: [17.458358689654172, 150.81281449511843, 0.6531441431492189]
    goal: [134.79064643080758, 145.3409239381031, 2.5923652791474803]
  - type: unicycle_first_order_0_sphere
    start: [157.25528682888972, 46.356944003945394, 2.725756346038861]
    goal: [53.27339153417779, 61.78662300392125, 0.12838511836783573]
  - type: unicycle_first_order_0_sphere
    start: [128.15424146600716, 161.71438560038607, -2.2344547170255886]
    goal: [187.94767616887248, 51.160722180411426, 0.04578602405021259]
  - type: unicycle_first_order_0_sphere
    start: [108.93673638942238, 103.86097099188167, -0.43044315418477064]
    goal: [43.786286894743384, 118.27888499842393, 1.0167640796687243]
  - type: unicycle_first_order_0_sphere
    start: [174.75460637279377, 232.33322914747436, 2.0185831936024874]
    goal: [144.46294223635533, 128.2035546748251, 0.5674780896844793]
  - type: unicycle_first_order_0_sphere
    start: [213.1852946671935, 79.19658058728287, 2.9076676170598983]
    goal: [164.20368095098175, 59.43584400351087, 1.1008542571745155]
  - type: unicycle_first_order_0_sphere
    start: [100.05962410809545, 176.12644894029515, -0.6374065697882307]
    goal: [4.848695238715164, 52.01352462176667, 1.6266407863486494]
  - type: unicycle_first_order_0_sphere
    start: [166.9968047587756, 114.78197823163953, -3.062347331509526]
    goal: [67.38311725846468, 206.93015439562103, 0.7426791746510757]
  - type: unicycle_first_order_0_sphere
    start: [16.279958011069183, 143.06258780118958, 2.4665090697667393]
    goal: [113.03456667836471, 53.6567814542736, -0.10704564984144582]
  - type: unicycle_first_order_0_sphere
    start: [62.48269532025785, 92.77247704927542, -2.2974642699326817]
    goal: [229.29719934235123, 184.80784678541133, 2.7294370247088917]
  - type: unicycle_first_order_0_sphere
    start: [161.30779132376009, 25.406394244565536, -1.865803350632683]
    goal: [159.6187165651047, 41.60159464072315, 1.3460543962990927]
  - type: unicycle_first_order_0_sphere
    start: [217.44760155786892, 148.91515086164975, -1.253000931607217]
    goal: [120.78491065824441, 63.654358534757904, 2.8775816981852884]
  - type: unicycle_first_order_0_sphere
    start: [80.24904053541866, 99.75018178151976, 3.0442722918280136]
    goal: [189.71622281765838, 196.1192605442344, -2.3064529175923627]
  - type: unicycle_first_order_0_sphere
    start: [79.23664934761007, 126.35575307726525, 2.3538349909782594]
    goal: [31.103382015529633, 120.16059191914532, 2.515586381522967]
  - type: unicycle_first_order_0_sphere
    start: [193.61343474154157, 185.84251600351823, -1.4322341624454848]
    goal: [143.8120812398105, 228.42050162753492, 0.061850465762074425]
  - type: unicycle_first_order_0_sphere
    start: [47.65007430926517, 180.6756205685555, -2.769139883159808]
    goal: [118.86472847726374, 222.82193306055183, 1.535034934013571]
  - type: unicycle_first_order_0_sphere
    start: [73.78652659864565, 134.69627329080078, 0.6714034119452719]
    goal: [42.362025680055886, 224.61854234379297, -3.0905722531507474]
  - type: unicycle_first_order_0_sphere
    start: [80.83427677426938, 56.2856035135806, -1.0226087099778338]
    goal: [177.31307274791448, 111.28513855202884, 1.761891138754403]
  - type: unicycle_first_order_0_sphere
    start: [167.91615370111487, 162.94353234331794, 1.5262227078196826]
    goal: [27.834802876607686, 213.47679240152803, -1.078370569162491]
  - type: unicycle_first_order_0_sphere
    start: [216.57166383210756, 60.845985110796526, 0.7275059040079506]
    goal: [100.17893113694119, 58.243972325999316, -3.0302792616030336]
  - type: unicycle_first_order_0_sphere
    start: [39.39887736788113, 13.025735552363784, -1.1870941364052097]
    goal: [199.68523555500204, 206.01507356845073, -1.641073663261986]
  - type: unicycle_first_order_0_sphere
    start: [207.67217209362119, 72.8364420905374, -0.9668164987828072]
    goal: [89.48553149199547, 42.355462107458656, -1.5473449172490619]
  - type: unicycle_first_order_0_sphere
    start: [142.3128183769613, 218.42637049403723, 2.8497381497240495]
    goal: [211.48830169034346, 88.39460839309284, -0.36882209182130055]
  - type: unicycle_first_order_0_sphere
    start: [114.22582502143506, 102.63722247778256, -1.6159273492455664]
    goal: [98.03753102222312, 37.37315657896423, -0.3684614719970809]
  - type: unicycle_first_order_0_sphere
    start: [76.12831224590597, 24.57126335284684, -1.2622144835343847]
    goal: [3.1576050147988415, 28.425227457605278, -0.9450002622420706]
  - type: unicycle_first_order_0_sphere
    start: [193.8086298004412, 41.42924448377584, 2.6981542999423205]
    goal: [190.62291995736516, 24.7064796567253, 1.5159779392336787]
  - type: unicycle_first_order_0_sphere
    start: [12.009610400488674, 110.06354373426956, -0.5796572402309712]
    goal: [199.37163596233447, 155.02011247100774, -2.1174564297379215]
  - type: unicycle_first_order_0_sphere
    start: [73.49770570727635, 176.7931110055615, -0.5498125154096969]
    goal: [63.19250645175104, 61.15322287724918, -1.994518610393879]
  - type: unicycle_first_order_0_sphere
    start: [190.2495100229756, 229.52558767869576, 0.706891626017689]
    goal: [24.895953686487672, 230.14098114846786, -0.7561656315807452]
  - type: unicycle_first_order_0_sphere
    start: [124.74054001069447, 145.92580116085583, -0.017015768524559327]
    goal: [9.331454297149868, 227.04881552903507, -2.8565652747915573]
  - type: unicycle_first_order_0_sphere
    start: [123.79311846666275, 170.78909078380462, 1.9926245734975945]
    goal: [1.2666570195819575, 44.121689105472406, 0.7591631448314251]
  - type: unicycle_first_order_0_sphere
    start: [220.24397650919505, 159.56649518667294, 2.5252855514945978]
    goal: [14.390328203662765, 223.93271446589864, -0.41290315065414473]
  - type: unicycle_first_order_0_sphere
    start: [103.37495810819131, 175.3950046845239, -0.6833963589518137]
    goal: [40.972686418119025, 2.2853649336938333, -1.9888515908552677]
  - type: unicycle_first_order_0_sphere
    start: [100.6546690151042, 147.3678444339644, 0.9806112753252796]
    goal: [182.17712611962844, 34.939579621391715, -1.3629003539208169]
  - type: unicycle_first_order_0_sphere
    start: [46.39002833465358, 99.93118227264252, -2.0472403752887285]
    goal: [203.9785809972581, 122.36397591515323, -0.8595050658442207]
  - type: unicycle_first_order_0_sphere
    start: [33.408743495536655, 118.99197697353654, 2.098963166722559]
    goal: [1.4958803221919212, 142.3238266894509, 1.0878197091378556]
  - type: unicycle_first_order_0_sphere
    start: [148.80781461268495, 137.31927449308415, -2.3753079595945543]
    goal: [196.8192134507293, 226.94401241840606, -2.6938006928569096]
  - type: unicycle_first_order_0_sphere
    start: [218.61063790571478, 49.22773638295986, 0.7948954328851938]
    goal: [224.14502433575242, 204.25707614662045, -0.22686616287382622]
  - type: unicycle_first_order_0_sphere
    start: [144.75102151926606, 2.9759884061826467, 0.08718285829789352]
    goal: [202.03852229690352, 90.87275063381404, 1.8558179401645143]
  - type: unicycle_first_order_0_sphere
    start: [40.422066131497004, 80.65894282847648, -1.2262249776807352]
    goal: [26.075547824879717, 181.15345351683789, 2.9530045730837573]
  - type: unicycle_first_order_0_sphere
    start: [117.99139872412479, 223.5029932266849, 1.7988203266203797]
    goal: [212.81161714024614, 104.12618729358121, -0.03855961041124534]
  - type: unicycle_first_order_0_sphere
    start: [91.54165384882931, 131.05900997186083, -1.010372025799939]
    goal: [126.03228842320813, 212.9429436347329, -0.8749402147984315]
  - type: unicycle_first_order_0_sphere
    start: [176.4083353012442, 99.7310966742603, 1.4118336881281088]
    goal: [155.6514125613843, 158.4880193217051, -2.45861407860291]
  - type: unicycle_first_order_0_sphere
    start: [204.49654038772312, 156.51996014095627, -0.7819442440032116]
    goal: [48.07672040583052, 185.77870464138257, -2.46620718455184]
  - type: unicycle_first_order_0_sphere
    start: [103.02886688233134, 186.2717889311162, 2.039842404839021]
    goal: [111.86618488727203, 203.04936799115134, -1.5487399492889136]
  - type: unicycle_first_order_0_sphere
    start: [209.0272149019024, 96.91145474903583, 0.42136209171045635]
    goal: [60.88141331438949, 159.3954118201809, -2.1023376160003373]
  - type: unicycle_first_order_0_sphere
    start: [97.77052182039698, 228.03077312708706, -2.440623181451609]
    goal: [185.60354172255657, 207.47985822197256, 1.3005916820279007]
  - type: unicycle_first_order_0_sphere
    start: [2.0665314679396727, 61.83605429542694, -0.9842777154731817]
    goal: [23.619542279059353, 33.325914734685036, 1.4022260825665143]
  - type: unicycle_first_order_0_sphere
    start: [145.9760048019143, 37.486854353041025, 3.0552772873979555]
    goal: [203.83838078075192, 116.08572724866472, 0.6431363027254444]
  - type: unicycle_first_order_0_sphere
    start: [195.71040461346453, 28.833979009149896, -1.1845984462194052]
    goal: [65.22574364288418, 127.90018482528245, 1.2765164110846712]
  - type: unicycle_first_order_0_sphere
    start: [69.62666805002475, 164.3235569868039, 1.6975988390908023]
    goal: [68.25470919709235, 140.07652909282837, -0.05558948316326928]
  - type: unicycle_first_order_0_sphere
    start: [201.34540416138833, 9.865198840669366, 1.614828991504429]
    goal: [49.17267272682996, 203.446327180623, -3.0584638673351523]
  - type: unicycle_first_order_0_sphere
    start: [145.63615328968604, 53.207938487224425, 0.7476366377967913]
    goal: [140.98942130349323, 34.26568753211768, 1.0146855600466642]
  - type: unicycle_first_order_0_sphere
    start: [71.97809983106599, 71.82000626847497, 1.1200469318941009]
    goal: [50.99824334273304, 139.08599445239443, 2.3943538124738737]
  - type: unicycle_first_order_0_sphere
    start: [193.02989541918845, 9.885130895831344, -1.968725446039105]
    goal: [170.05059116833533, 198.6241491706937, -1.8036086556415858]
  - type: unicycle_first_order_0_sphere
    start: [162.30058645292291, 177.71716211291704, 2.7158938711735843]
    goal: [126.7943202837109, 217.9784785038683, 1.0174124479301785]
  - type: unicycle_first_order_0_sphere
    start: [222.96241382998406, 7.575043027370025, -0.4024400554397558]
    goal: [119.65897455346393, 32.5230559274877, -2.8442633073761634]
  - type: unicycle_first_order_0_sphere
    start: [98.59385352368814, 154.10006968464407, 0.15770996512351543]
    goal: [31.775315594917164, 42.2317703109554, -0.6879661035890661]
  - type: unicycle_first_order_0_sphere
    start: [38.289170077852674, 224.6929990488659, 0.29827750923551255]
    goal: [79.81186099700199, 162.84834866265552, -2.5408880660862883]
  - type: unicycle_first_order_0_sphere
    start: [12.268789936374002, 7.167004474723377, -1.9952609739870566]
    goal: [131.1198513506629, 109.47816056047448, -2.6529474892641636]
  - type: unicycle_first_order_0_sphere
    start: [131.94767572136908, 68.09246254944865, -2.3560879621935538]
    goal: [193.83390076934091, 26.29941982980406, 1.1170624446499566]
  - type: unicycle_first_order_0_sphere
    start: [16.081672277748694, 26.412367906609283, 0.380559260362094]
    goal: [104.04177735089947, 158.69758161088234, 0.23064563595800358]
  - type: unicycle_first_order_0_sphere
    start: [65.3842365352376, 8.27653582520376, 1.9640934860492827]
    goal: [124.39996010677416, 37.229390175573876, -2.3150338771663983]
  - type: unicycle_first_order_0_sphere
    start: [137.39180085596237, 103.859061165171, -0.5636015981180744]
    goal: [6.247585967303884, 230.89688815190846, 1.2119848602971608]
  - type: unicycle_first_order_0_sphere
    start: [77.24110939864852, 196.06380835451574, 0.01547091311763138]
    goal: [24.351424369104805, 98.1785089876111, -2.0106579177460846]
  - type: unicycle_first_order_0_sphere
    start: [144.90662315855195, 156.0154501268907, -0.6083921426220131]
    goal: [170.5765027116337, 214.94403119598817, 3.013208192137836]
  - type: unicycle_first_order_0_sphere
    start: [154.35348165432063, 98.92267485836193, 0.7433289698772394]
    goal: [49.21656892751573, 180.4695291001441, -1.2663369637825295]
  - type: unicycle_first_order_0_sphere
    start: [137.6177309861387, 41.96801676280042, 1.6807078966495625]
    goal: [14.857952767178423, 218.1816873479422, -0.6163716541536779]
  - type: unicycle_first_order_0_sphere
    start: [6.819633981420913, 176.9939959150644, -1.600917472864589]
    goal: [201.20629377497278, 144.45688427941306, -2.47966943502247]
  - type: unicycle_first_order_0_sphere
    start: [134.08303883522746, 155.49210807702053, 2.5249850817925372]
    goal: [38.64869617667514, 11.889593381680518, 2.9120996520250646]
  - type: unicycle_first_order_0_sphere
    start: [81.24155494968609, 30.85237918675071, 0.7870031022013544]
    goal: [132.28949521793425, 209.68776673323578, -0.9164522327185964]
  - type: unicycle_first_order_0_sphere
    start: [119.21352226942618, 89.75046409074082, -0.1515873903878533]
    goal: [48.11070370148108, 42.71906789972232, 0.7039206924126402]
  - type: unicycle_first_order_0_sphere
    start: [201.74576485316592, 199.19334011791128, -1.9060728782253247]
    goal: [43.0660767476572, 180.7307851953922, -0.6941884999928156]
  - type: unicycle_first_order_0_sphere
    start: [214.26580722156456, 158.7580765085374, 1.911688149164692]
    goal: [61.713829408947674, 162.14156194298246, -0.25977942720491676]
  - type: unicycle_first_order_0_sphere
    start: [161.94931790772011, 37.293707740392506, -0.17599334080998252]
    goal: [31.825868321359586, 154.7131881639142, 0.469476654448608]
  - type: unicycle_first_order_0_sphere
    start: [134.49154382660515, 50.10141070687402, -1.903137592011173]
    goal: [136.75813003136957, 9.971004643407841, -0.5959769152290062]
  - type: unicycle_first_order_0_sphere
    start: [135.94042616886142, 71.23270515646466, -1.2514612932959885]
    goal: [128.97008200982359, 189.99076358149773, 1.543368171777888]
  - type: unicycle_first_order_0_sphere
    start: [78.55920569523732, 228.15538873701405, -2.248256023427284]
    goal: [48.72779237809903, 209.04284894315566, -0.9043105368311872]
  - type: unicycle_first_order_0_sphere
    start: [183.0160303382548, 126.17993712800049, 2.2553286009114117]
    goal: [149.61535528312157, 179.12577098307472, -2.7397755020339796]
  - type: unicycle_first_order_0_sphere
    start: [147.34150211505997, 222.21496552199307, -0.7394989109556573]
    goal: [48.04871023243119, 125.30006324204955, 2.2061195193729963]
  - type: unicycle_first_order_0_sphere
    start: [128.81020890147298, 188.81730942795414, -2.1234346826685853]
    goal: [57.853940788594365, 4.08927276810112, -2.31887575424471]
  - type: unicycle_first_order_0_sphere
    start: [131.90788341492583, 92.83801444954074, -1.5261394208071026]
    goal: [125.68521079155776, 65.1554816683051, 1.8030606046559443]
  - type: unicycle_first_order_0_sphere
    start: [116.4620904116836, 114.0146998755615, -0.8512405589147676]
    goal: [232.37735863115887, 184.61807541691607, 1.3657882493989488]
  - type: unicycle_first_order_0_sphere
    start: [181.6230504614008, 211.08871380695692, -1.6900707174785732]
    goal: [77.94165700448936, 172.3486616934822, -1.5171310890692564]
  - type: unicycle_first_order_0_sphere
    start: [198.38376400783983, 180.7761579133676, 1.3257421245400023]
    goal: [189.36441870653502, 72.88306442062414, -0.8074955123902408]
  - type: unicycle_first_order_0_sphere
    start: [96.43691999143458, 16.400363701579803, 1.1323531388672894]
    goal: [84.58515998956292, 131.64894640710233, -0.6400526904149504]
  - type: unicycle_first_order_0_sphere
    start: [220.54645626227557, 103.02682509455484, 1.3335259807128699]
    goal: [228.7285264051811, 94.74205613490386, 2.42803367374644]
  - type: unicycle_first_order_0_sphere
    start: [11.230746005370662, 167.3058688879812, -2.473357419589105]
    goal: [139.25063874488487, 201.7962289660115, -2.2634029254803316]
  - type: unicycle_first_order_0_sphere
    start: [205.1588087522167, 117.17732805530416, 0.09674299612645587]
    goal: [59.48704154133514, 228.39718088420807, -2.73308987201103]
  - type: unicycle_first_order_0_sphere
    start: [209.56974015520169, 142.92618035370262, 0.5818105173339099]
    goal: [80.04300536872456, 106.17852435428544, -1.5135595513866413]
  - type: unicycle_first_order_0_sphere
    start: [10.821120959570186, 196.4965937678468, 2.1918411834063862]
    goal: [115.73455194964393, 106.67304097298499, -3.038179489031926]
  - type: unicycle_first_order_0_sphere
    start: [180.2679556471352, 72.99195008235598, 2.0450883296356297]
    goal: [4.781738137194477, 150.05106071809956, -1.9290796041851515]
  - type: unicycle_first_order_0_sphere
    start: [232.58466249095926, 59.33990903215164, 0.0576673826100742]
    goal: [144.82597216972403, 174.60387112092363, 1.4677199145116377]
  - type: unicycle_first_order_0_sphere
    start: [195.0761594568081, 82.21589845267663, -2.7316746655763633]
    goal: [137.09072038313, 88.88811035135218, 0.7416637006667011]
  - type: unicycle_first_order_0_sphere
    start: [93.62061623024744, 125.37620301153618, 0.8897403688804824]
    goal: [123.11678658369503, 117.009982153738, 2.2483784715399073]
  - type: unicycle_first_order_0_sphere
    start: [208.5133801654697, 155.02729655255143, 0.8357734170950741]
    goal: [179.14835608460652, 216.82558256244894, 2.647478447625182]
  - type: unicycle_first_order_0_sphere
    start: [62.98291632390203, 59.110448340334216, 0.6618636663612167]
    goal: [180.389786119114, 77.50325526590944, 1.9062892026402238]
  - type: unicycle_first_order_0_sphere
    start: [179.05029187689425, 7.426391152226483, 2.112176735871085]
    goal: [218.0338630891914, 9.917598621063147, -0.8777478829489787]
  - type: unicycle_first_order_0_sphere
    start: [233.08260786053705, 8.227989969384636, -2.2251692670986682]
    goal: [153.39278805387795, 57.0408032982114, -1.7728638242775012]
  - type: unicycle_first_order_0_sphere
    start: [69.39615624832474, 106.61207345580605, -2.649460383861675]
    goal: [39.44160294557698, 1.0895366920590077, 0.1661289089370115]
  - type: unicycle_first_order_0_sphere
    start: [216.06549452524493, 101.89575272392682, -0.29101296273401545]
    goal: [128.03457019367076, 75.7448161366274, -2.3228721109631825]
  - type: unicycle_first_order_0_sphere
    start: [143.71773887143843, 13.929989712614049, 1.1163013323953601]
    goal: [157.95107716611557, 58.815660034951, 2.7794142190840665]
  - type: unicycle_first_order_0_sphere
    start: [23.266767950096874, 49.87550350065597, -0.009074640221280905]
    goal: [203.6556138481475, 68.59155766716482, 0.5554709858732756]
  - type: unicycle_first_order_0_sphere
    start: [27.295004383207633, 167.07696366422198, 2.6080646790573008]
    goal: [46.34082433323796, 52.05105157006901, 1.5928186772046526]
  - type: unicycle_first_order_0_sphere
    start: [137.99958941673304, 158.02611410051648, -2.0378006095581327]
    goal: [208.4268595033493, 98.31376114655073, -2.501066352878232]
  - type: unicycle_first_order_0_sphere
    start: [4.588399041103973, 187.71833274689348, -0.6664642981796494]
    goal: [8.939664342330406, 154.7783122112734, 0.3117136954772737]
  - type: unicycle_first_order_0_sphere
    start: [169.92715319593952, 120.1595435670739, 1.8940922253487589]
    goal: [230.38194500355493, 140.56749343175895, -0.6342994056944349]
  - type: unicycle_first_order_0_sphere
    start: [220.4726958465716, 187.43398792975924, -1.3997667688747792]
    goal: [90.90788793719057, 64.97193905916593, 2.5398328074527]
  - type: unicycle_first_order_0_sphere
    start: [159.22448459061883, 5.788527018103966, 1.9461113623013864]
    goal: [221.54925111703258, 221.08055924577084, 1.8972771425022286]
  - type: unicycle_first_order_0_sphere
    start: [2.153290342819096, 50.20088437835914, 1.585684012897561]
    goal: [231.29821647898655, 203.46000129119207, 1.3656144028125023]
  - type: unicycle_first_order_0_sphere
    start: [82.58451416085121, 88.83805369966805, 1.8402719397813172]
    goal: [12.02064856238499, 204.9332221835388, -2.042438465566121]
  - type: unicycle_first_order_0_sphere
    start: [70.09097803831011, 32.43179562201331, 1.562725587598444]
    goal: [63.6474474361419, 96.3913030559361, -0.41815820509370605]
  - type: unicycle_first_order_0_sphere
    start: [143.9567661334552, 179.00956236764932, -2.157787306257353]
    goal: [72.85098434961355, 121.99181495421192, -0.8604656203584335]
  - type: unicycle_first_order_0_sphere
    start: [179.38686180023495, 130.30283263056302, -0.7972271643932194]
    goal: [199.1628442169656, 114.19842200920364, 2.3242608450620628]
  - type: unicycle_first_order_0_sphere
    start: [14.864505033803733, 5.521170766940367, -0.32450021642181115]
    goal: [219.94610011494217, 143.25289316133114, 3.049729805006062]
  - type: unicycle_first_order_0_sphere
    start: [113.99117491604949, 82.10089789622621, 0.5221346535182549]
    goal: [105.18919072347232, 225.69893246126418, -1.6328475283053254]
  - type: unicycle_first_order_0_sphere
    start: [132.9651330554079, 170.84024438299875, -3.118121890966256]
    goal: [53.372485940235165, 35.28883290122866, 2.8019505146898114]
  - type: unicycle_first_order_0_sphere
    start: [77.23325476707267, 14.502958401676242, 0.5441191337557258]
    goal: [192.35051819759178, 166.67478808379542, -0.5050794739697326]
  - type: unicycle_first_order_0_sphere
    start: [1.9782092994208131, 150.88697641904557, -0.38273031504319377]
    goal: [87.41770953604737, 124.77466512039223, 0.16584678826272814]
  - type: unicycle_first_order_0_sphere
    start: [172.85158425601523, 187.5836163252365, -1.073268614282366]
    goal: [89.46589930816515, 159.03128586433402, -1.0078193098589292]
  - type: unicycle_first_order_0_sphere
    start: [191.77507672808562, 39.57102013173633, 2.439766033687105]
    goal: [99.1311561097252, 168.68841348842057, 1.0876360716162425]
  - type: unicycle_first_order_0_sphere
    start: [227.38003930123685, 149.96290646436628, 0.04990135984527555]
    goal: [204.18077577737336, 79.79482657665736, -1.4688384145664661]
  - type: unicycle_first_order_0_sphere
    start: [154.19279856194, 129.22984160311, 2.803020659216587]
    goal: [222.9161773496542, 82.31153665806893, 0.36790011713065596]
  - type: unicycle_first_order_0_sphere
    start: [89.99538978647709, 182.08065948306228, 1.9860767871424754]
    goal: [195.08344685343553, 158.79312393317687, 1.6237103231912347]
  - type: unicycle_first_order_0_sphere
    start: [153.15599048605395, 209.4487347215377, -0.515691047737667]
    goal: [227.38669509358724, 41.78905257018338, 0.2487746453666091]
  - type: unicycle_first_order_0_sphere
    start: [123.49057292799563, 213.89530991312319, 0.3853980316522354]
    goal: [168.64107779142373, 114.92816343013408, 2.199058251402991]
  - type: unicycle_first_order_0_sphere
    start: [145.09452155969518, 148.78218809701502, -2.125153307116367]
    goal: [212.56323480345728, 1.1146592285042305, -2.8899111419046766]
  - type: unicycle_first_order_0_sphere
    start: [54.922555151427325, 218.94453682988677, 0.1284108004571647]
    goal: [156.6544896247239, 9.853109362469574, -1.0548201886820752]
  - type: unicycle_first_order_0_sphere
    start: [100.46647741396377, 32.03304652771411, -1.1790804330160194]
    goal: [195.49768692534073, 75.05365200216656, 1.9214209112983358]
  - type: unicycle_first_order_0_sphere
    start: [154.94127279429105, 4.851667361146363, 1.7833075105972167]
    goal: [135.3619211564053, 40.170554764496444, -1.1249671664047893]
  - type: unicycle_first_order_0_sphere
    start: [138.616165863977, 137.81308153593778, -3.017660326664727]
    goal: [79.5955588392114, 212.27569234780563, 1.3646600959164052]
  - type: unicycle_first_order_0_sphere
    start: [19.41843731503613, 114.1820747736334, 1.6500203926619026]
    goal: [212.80801977960436, 197.70910157855485, -1.691132570910998]
  - type: unicycle_first_order_0_sphere
    start: [117.96833942209469, 67.50578200442163, -0.7034657077268012]
    goal: [16.524250846391617, 52.37432265565872, 0.3212336104855238]
  - type: unicycle_first_order_0_sphere
    start: [81.07121303763297, 112.99102384390916, -3.1187964285526815]
    goal: [45.58104475758516, 187.08859252341992, 2.983832802155076]
  - type: unicycle_first_order_0_sphere
    start: [79.06033708783166, 43.05619502730634, 1.978397103617783]
    goal: [224.92115798946398, 23.707163700350655, -1.5232824504638776]
  - type: unicycle_first_order_0_sphere
    start: [124.93717079216641, 179.21829704448842, -0.013041630352582434]
    goal: [174.61915554964338, 121.43206945301498, 0.6562290201469332]
  - type: unicycle_first_order_0_sphere
    start: [84.25830813721808, 209.83842617428272, 1.7559955297811785]
    goal: [221.2391094056951, 10.086060341518852, 1.8636783863384103]
  - type: unicycle_first_order_0_sphere
    start: [48.63563820006401, 140.44884873784446, 1.5199397004226904]
    goal: [13.057403389580328, 145.33156681345852, -0.9610776733717379]
  - type: unicycle_first_order_0_sphere
    start: [147.34510644688143, 60.66863608524813, 3.11597352387676]
    goal: [192.73627398969677, 48.17208680160955, -0.6226400839155777]
  - type: unicycle_first_order_0_sphere
    start: [2.0720711188966088, 11.85390347128598, -1.9233993537002174]
    goal: [64.7800699017452, 32.04859433036781, -0.621563395938336]
  - type: unicycle_first_order_0_sphere
    start: [94.1291567048013, 138.13026043245094, 2.9887436418473134]
    goal: [88.3946776746152, 7.7876054562260935, 1.2277346235524549]
  - type: unicycle_first_order_0_sphere
    start: [18.587521692426836, 64.93933171777567, 1.2788282426963722]
    goal: [221.9009741712032, 103.48017906174279, -2.0846397229489013]
  - type: unicycle_first_order_0_sphere
    start: [10.250589532998594, 82.69469226157032, -1.6307933863857944]
    goal: [155.03137632955958, 223.35461942562978, -2.704615690369252]
  - type: unicycle_first_order_0_sphere
    start: [67.18572554600532, 225.25073451795947, -0.03153108336199484]
    goal: [82.7340222694361, 231.38712477616752, -0.29368817893097576]
  - type: unicycle_first_order_0_sphere
    start: [115.45750978626431, 57.09550077818838, 2.0592161239760527]
    goal: [59.286067616644196, 165.07709621628626, -1.8530268887957073]
  - type: unicycle_first_order_0_sphere
    start: [184.08256209515346, 140.24634480295694, -1.647453190265957]
    goal: [68.4441047357152, 126.37137189267952, -3.0900920559940763]
  - type: unicycle_first_order_0_sphere
    start: [110.59418909404565, 196.5083116790529, 1.1852375020505974]
    goal: [28.87140148968026, 7.340697036481065, 0.8052181622949872]
  - type: unicycle_first_order_0_sphere
    start: [153.69384062160205, 75.2173865209891, -2.9510234370801562]
    goal: [151.67091748822088, 158.69061866804256, 2.4513894252117483]
  - type: unicycle_first_order_0_sphere
    start: [182.3692726980577, 96.2838335449727, 0.0183750711855577]
    goal: [9.888181787590975, 126.73053572394444, -2.8512740688128813]
  - type: unicycle_first_order_0_sphere
    start: [103.91957678964172, 187.36373847218252, 1.1702083448839433]
    goal: [148.1381330125775, 44.250512791200855, -0.0891467174629601]
  - type: unicycle_first_order_0_sphere
    start: [123.76916712039132, 145.39555529136575, -1.346178612048717]
    goal: [55.110036960783006, 86.21156628792734, 0.0022428635241458217]
  - type: unicycle_first_order_0_sphere
    start: [158.5213968290366, 35.408420852094196, -0.16788238542473088]
    goal: [81.97279231686505, 175.0250417455949, -1.3034413656045667]
  - type: unicycle_first_order_0_sphere
    start: [163.44459000430786, 213.15232314642182, 3.040547100778215]
    goal: [201.95873712009455, 196.87571575905554, -0.13958702854640315]
  - type: unicycle_first_order_0_sphere
    start: [68.26619281550397, 24.66499177510261, -0.8232145026401358]
    goal: [152.66716957684704, 122.8342436316781, 0.1838073707875627]
  - type: unicycle_first_order_0_sphere
    start: [62.10292937841776, 102.59491623169147, -0.6746874617286607]
    goal: [10.131529208356037, 171.75602066403496, 1.0440677250490396]
  - type: unicycle_first_order_0_sphere
    start: [40.59247469846823, 150.34306897113927, -2.3192543253396134]
    goal: [2.899306379242373, 48.67412093469374, -1.9091664765690504]
  - type: unicycle_first_order_0_sphere
    start: [204.14298568025853, 124.99712197972387, 2.521761318724675]
    goal: [193.71396222161084, 124.10489442494611, -1.6743915296699907]
  - type: unicycle_first_order_0_sphere
    start: [62.123293158269114, 150.33807094865475, -0.20083647597005738]
    goal: [76.22709271057985, 32.63795688727109, 3.032047554288374]
  - type: unicycle_first_order_0_sphere
    start: [8.400593936915078, 161.25178950705822, 0.11550935100742121]
    goal: [174.71802124651484, 175.64713166523413, -2.939450243395627]
  - type: unicycle_first_order_0_sphere
    start: [31.840228958050005, 219.14792857084197, -2.74338693788251]
    goal: [154.91240897594759, 66.79982447121097, 0.7674342701087906]
  - type: unicycle_first_order_0_sphere
    start: [121.52243071798387, 131.72403008500385, -0.26504406238198897]
    goal: [94.52816484664949, 64.32195231269094, 1.2819899011866251]
  - type: unicycle_first_order_0_sphere
    start: [125.94967427086797, 24.478720468775194, 1.1887219998083305]
    goal: [7.0239588957158805, 87.23783559433245, -2.5939098556323006]
  - type: unicycle_first_order_0_sphere
    start: [169.07879647906248, 73.58601905538016, -2.283631377455287]
    goal: [59.30012825433229, 117.19555002390452, -2.736096471670657]
  - type: unicycle_first_order_0_sphere
    start: [34.61369564678408, 98.48856302302875, 0.4568850685485293]
    goal: [188.95780804245098, 193.17401079239283, 2.2950417802978436]
  - type: unicycle_first_order_0_sphere
    start: [35.01311726271564, 61.320949980541904, -1.6990212398196523]
    goal: [42.71366394943316, 117.39657073190924, -1.4877924279047041]
  - type: unicycle_first_order_0_sphere
    start: [116.79761767181695, 38.07950976779388, -0.2989417010273385]
    goal: [219.7904196441077, 172.30812321549274, 1.669856074420636]
  - type: unicycle_first_order_0_sphere
    start: [99.5420745870917, 36.79501513549487, 0.6738571192052705]
    goal: [28.484273971060066, 40.20010729470057, -0.2616805357622076]
  - type: unicycle_first_order_0_sphere
    start: [133.22615973669537, 59.303351021011345, 0.6737522688174846]
    goal: [58.571843418328314, 19.392966183493844, -2.7173734329831363]
  - type: unicycle_first_order_0_sphere
    start: [192.2718039855337, 147.846735774097, 0.6948552511276516]
    goal: [30.92886564248154, 92.33076422641408, -0.6932562857759605]
  - type: unicycle_first_order_0_sphere
    start: [22.98072508962954, 185.55510375047518, 2.929362008024026]
    goal: [168.80320923869465, 18.493938807563715, 1.5234741659830853]
  - type: unicycle_first_order_0_sphere
    start: [104.02266674012333, 168.76617805779404, 0.5370760253548226]
    goal: [38.44495116091252, 108.42513444511133, 2.186169775313884]
  - type: unicycle_first_order_0_sphere
    start: [230.65891410372913, 165.06869907974607, -2.080112139613884]
    goal: [106.82850725089601, 200.33765408254857, 2.8519125147440203]
  - type: unicycle_first_order_0_sphere
    start: [110.7840814398278, 55.869330647771804, -1.1124915785809888]
    goal: [13.481722676190506, 87.61408472278171, 0.4339437283698402]
  - type: unicycle_first_order_0_sphere
    start: [51.28906624658758, 42.994736095174076, 2.450126908955821]
    goal: [184.02917796264563, 30.72685782697662, -1.6871849969781425]
  - type: unicycle_first_order_0_sphere
    start: [203.48707581862757, 27.163354526954112, 0.9368711884579053]
    goal: [218.53639099392728, 191.1722195678221, -0.42386240118164675]
  - type: unicycle_first_order_0_sphere
    start: [53.34461369121133, 39.80175053859006, 0.5851655331174612]
    goal: [129.31563197211844, 36.52944547144781, -0.19375279907249476]
  - type: unicycle_first_order_0_sphere
    start: [188.7095877221439, 61.00439334160731, -0.8977447375458727]
    goal: [59.2966433702689, 186.80080611960946, 1.6514426361759336]
  - type: unicycle_first_order_0_sphere
    start: [226.49641239168847, 143.15526823036825, 2.111303940623552]
    goal: [140.9559240735176, 86.42364120408656, -1.5160786776235546]
  - type: unicycle_first_order_0_sphere
    start: [201.08249285115443, 38.89547580362561, -2.3490172952560506]
    goal: [127.91540304298331, 152.87690307527703, -1.8960204498721072]
  - type: unicycle_first_order_0_sphere
    start: [200.2099688403128, 30.71270332607225, -1.5369842171015153]
    goal: [72.31559333398614, 159.43568293160266, 3.1407504976769003]
  - type: unicycle_first_order_0_sphere
    start: [76.75300683250858, 170.75912260593853, 2.6024899646294957]
    goal: [195.16538879034042, 34.80178332111485, 2.9443951462370173]
  - type: unicycle_first_order_0_sphere
    start: [124.04661095186158, 115.00930691319, 0.14057255851418438]
    goal: [146.40253898045765, 81.48186211303, -1.447920794715989]
  - type: unicycle_first_order_0_sphere
    start: [221.24900504487306, 210.4472869548258, 1.5298283650478588]
    goal: [19.566184797580743, 160.961250401247, 0.9611940192138348]
  - type: unicycle_first_order_0_sphere
    start: [25.455500287640778, 112.89647110724324, -2.020092483930169]
    goal: [114.92274143223575, 27.65673914972616, 0.7392377660185252]
  - type: unicycle_first_order_0_sphere
    start: [56.45017821819067, 67.29084412450517, 2.6670043073592744]
    goal: [47.37265297154505, 44.04272195936774, 1.1570661911278783]
  - type: unicycle_first_order_0_sphere
    start: [55.36129612476341, 96.15284887856163, 0.4123821900521154]
    goal: [178.85518690681474, 172.72891327489876, -2.0699839656613888]
  - type: unicycle_first_order_0_sphere
    start: [184.0189801219484, 145.9099396324122, -1.4722781766347053]
    goal: [206.53071759382544, 127.10456804612637, 2.3324211815671925]
  - type: unicycle_first_order_0_sphere
    start: [6.488952073294818, 67.7723299426904, 0.48284779480587137]
    goal: [119.64661145419244, 41.897016532671145, -0.03801361155346017]
  - type: unicycle_first_order_0_sphere
    start: [98.74024732030297, 225.40844852410194, 1.8524201645428953]
    goal: [179.7281610291177, 126.34337800241875, 0.1568184670491184]
  - type: unicycle_first_order_0_sphere
    start: [132.47620095855748, 180.75263160281526, -2.098711239221593]
    goal: [146.093817132977, 192.22164353067132, 0.6543399846796434]
  - type: unicycle_first_order_0_sphere
    start: [178.97384320773762, 47.44605394398417, 1.1877569046886638]
    goal: [40.75390768430501, 91.78733607499804, 0.1982033792404474]
  - type: unicycle_first_order_0_sphere
    start: [62.74916614376984, 128.66415639592356, -0.8111810928972778]
    goal: [68.19305944537643, 108.0304955549276, 1.406099220674296]
  - type: unicycle_first_order_0_sphere
    start: [116.04209812412107, 55.34328736396919, -0.3845759478362485]
    goal: [202.59647992269208, 206.85409416647093, 2.5517179050719125]
  - type: unicycle_first_order_0_sphere
    start: [65.06256710223147, 76.4963985750626, 2.0723185171972025]
    goal: [213.69167372041179, 22.006103252141145, 2.1957330555576933]
  - type: unicycle_first_order_0_sphere
    start: [46.983544478168945, 85.10239176275793, 1.4302365639156474]
    goal: [72.83129394646315, 180.2524535702594, -1.4224183729578064]
  - type: unicycle_first_order_0_sphere
    start: [75.49661311042323, 120.89989830968497, 1.8674153676611498]
    goal: [44.97503852229408, 188.87590426584705, 0.3536424150263291]
  - type: unicycle_first_order_0_sphere
    start: [196.84722412447852, 157.23930106858117, -2.1714455355665967]
    goal: [145.45394074041818, 182.92464916675294, 2.348585579690493]
  - type: unicycle_first_order_0_sphere
    start: [222.875339025146, 178.24816056748276, -2.3283916255363106]
    goal: [153.87727477572201, 102.19590906732799, 0.6111434216569154]
  - type: unicycle_first_order_0_sphere
    start: [10.356510098384543, 141.95519483328945, -0.1926713592029503]
    goal: [168.6088665269869, 108.64155832220008, -2.269183878055177]
  - type: unicycle_first_order_0_sphere
    start: [202.03687179870076, 179.90213256216236, -1.4918803741734206]
    goal: [66.8491635097274, 111.19394223403988, -2.2206106878055616]
  - type: unicycle_first_order_0_sphere
    start: [116.9325475704092, 95.49451828920387, -1.784191296693128]
    goal: [96.43945050080124, 66.75577165665432, 0.7148057192920945]
  - type: unicycle_first_order_0_sphere
    start: [77.59783246746979, 143.39906242573372, -2.0308642254686546]
    goal: [109.88911321468962, 66.27327717460354, 1.0272772435592197]
  - type: unicycle_first_order_0_sphere
    start: [14.502819102901421, 186.00711152797197, -2.164446925306871]
    goal: [182.67780958505048, 123.85475214645056, -1.640861217428118]
  - type: unicycle_first_order_0_sphere
    start: [69.27765177049832, 127.21406967811386, -2.8086888393118574]
    goal: [225.28633051833583, 176.52435262324192, -2.8393815846910586]
  - type: unicycle_first_order_0_sphere
    start: [78.9113751348058, 224.08216028702816, 1.8210235678109115]
    goal: [190.26963326708102, 21.754114585860723, 0.46520487822443224]
  - type: unicycle_first_order_0_sphere
    start: [209.07108938465365, 144.80319755510286, 0.3058319153123392]
    goal: [39.56464178994923, 125.88554098603647, -1.8792066817995638]
  - type: unicycle_first_order_0_sphere
    start: [208.126176860888, 189.7295091813018, 2.388965267128256]
    goal: [206.34842095441493, 103.59060758069899, -0.038926461566453074]
  - type: unicycle_first_order_0_sphere
    start: [61.96427675808132, 111.69840817455614, -2.5288086400031835]
    goal: [123.89992543822603, 27.78482544290313, -1.9154875743445303]
  - type: unicycle_first_order_0_sphere
    start: [120.48902769056566, 194.99161141172036, 1.64594064978957]
    goal: [36.6122471338682, 42.35708887603823, 1.261471837367825]
  - type: unicycle_first_order_0_sphere
    start: [220.31193898771738, 102.10625485353036, -1.3517992296287824]
    goal: [180.34369938285647, 139.1768439170257, -2.6278399121780844]
  - type: unicycle_first_order_0_sphere
    start: [123.26881158918472, 4.136153512468478, -3.0806621305056994]
    goal: [35.09201509260506, 35.36297020274945, 1.175496923045995]
  - type: unicycle_first_order_0_sphere
    start: [52.839113758097646, 142.24418629207196, 0.7894772318837346]
    goal: [68.20341835758391, 167.67650405752067, -1.6100175336459555]
  - type: unicycle_first_order_0_sphere
    start: [181.6225514753717, 59.60407406441146, 0.5235572312460683]
    goal: [212.16750883022678, 190.22749029125399, -0.0594122198856315]
  - type: unicycle_first_order_0_sphere
    start: [41.53607129273403, 8.209837547466798, -0.974139243407409]
    goal: [185.03107442009986, 209.830787120756, -0.5176192337679493]
  - type: unicycle_first_order_0_sphere
    start: [103.04799826965376, 13.821859973769161, -0.3343581482138025]
    goal: [47.307743134181706, 207.93714192695808, 2.15337001706118]
  - type: unicycle_first_order_0_sphere
    start: [158.4452658145009, 210.28822864466525, 1.329979935107307]
    goal: [85.2163475453797, 79.52318253080033, 0.7771807605839482]
  - type: unicycle_first_order_0_sphere
    start: [79.30374937056479, 199.48053402178115, -1.256147641275391]
    goal: [106.38500274193585, 2.177966847509687, -0.42234321631590577]
  - type: unicycle_first_order_0_sphere
    start: [52.180007971338185, 121.8815028683847, -0.7102408730112875]
    goal: [9.526018821416143, 46.217476236030414, -1.7737801088379426]
  - type: unicycle_first_order_0_sphere
    start: [120.0504450203104, 8.682998182128184, -2.7606622005049894]
    goal: [168.37074028093983, 90.53320432419946, 1.556486679253915]
  - type: unicycle_first_order_0_sphere
    start: [182.26027182764344, 122.90961708984868, 1.4369750761168323]
    goal: [218.87853307081954, 198.18200108924214, 1.614743388375155]
  - type: unicycle_first_order_0_sphere
    start: [79.22528660636841, 123.9546614946077, 2.1929509058451773]
    goal: [23.534095353421645, 119.92569490707733, 2.639929193420447]
  - type: unicycle_first_order_0_sphere
    start: [205.93730930484298, 78.90334269047524, -0.5662542848235668]
    goal: [77.20714804355741, 129.56280983557014, 0.7967600017382015]
  - type: unicycle_first_order_0_sphere
    start: [120.10998202978868, 78.91832642724962, 1.3214056456047318]
    goal: [172.4927108687977, 108.84458276023152, -0.9982934245353974]
  - type: unicycle_first_order_0_sphere
    start: [41.37490283143021, 31.60077286608957, 2.9870044261960755]
    goal: [57.75780777214576, 192.07693875132338, -2.8677302544440506]
  - type: unicycle_first_order_0_sphere
    start: [49.45385259244539, 23.21490226225445, 0.7264462922879606]
    goal: [201.49112508650728, 83.37583657317359, 2.4793827594987228]
  - type: unicycle_first_order_0_sphere
    start: [59.82134996471007, 22.33385364185944, -1.6253434461900207]
    goal: [37.238235427277296, 142.99637948944076, -2.7100108311819886]
  - type: unicycle_first_order_0_sphere
    start: [169.65890295897137, 46.89399782795652, 2.250898314058076]
    goal: [113.61565795163203, 163.38515377510393, -0.937563405883783]
  - type: unicycle_first_order_0_sphere
    start: [200.0576214401974, 157.1101366737723, 2.9968714412920487]
    goal: [209.41140134682124, 145.05584472518484, -2.7582691896990745]
  - type: unicycle_first_order_0_sphere
    start: [76.55328882580166, 231.5923555335611, 0.5203579328158887]
    goal: [10.136767131431967, 112.05618400493599, -1.9868562930169522]
  - type: unicycle_first_order_0_sphere
    start: [76.97473625735778, 8.539909608428845, -2.1088780804115395]
    goal: [163.9471229824099, 180.6949800487755, 1.8411259932455133]
  - type: unicycle_first_order_0_sphere
    start: [120.58184778367918, 112.48727418514659, -0.5697206673349173]
    goal: [160.08182190084938, 34.67564026699152, -0.5980422908525518]
  - type: unicycle_first_order_0_sphere
    start: [37.80491031417089, 133.89316355057758, 1.7368487037644496]
    goal: [140.35243132246694, 91.30541432759489, 2.7004709474902286]
  - type: unicycle_first_order_0_sphere
    start: [143.15082974021723, 93.91381632247082, -1.3163179733049852]
    goal: [101.3507168316757, 76.26894069551652, 2.769562989727885]
  - type: unicycle_first_order_0_sphere
    start: [86.82562235973424, 136.77435858566844, 1.5786027942952146]
    goal: [138.9552247573177, 218.15492895391858, 0.13816864959087338]
  - type: unicycle_first_order_0_sphere
    start: [160.30331528587382, 174.18131502024514, 2.439247058264426]
    goal: [125.50749686819124, 58.110472956735336, -1.4998508682071434]
  - type: unicycle_first_order_0_sphere
    start: [14.492845439086695, 34.210798761424385, -0.026493083589112842]
    goal: [121.64897814426658, 111.36485344132598, 0.8319622792992831]
  - type: unicycle_first_order_0_sphere
    start: [16.738143320221408, 15.656282954205304, 2.54007619126672]
    goal: [30.74156239327892, 193.55927503780535, -0.42579939498424757]
  - type: unicycle_first_order_0_sphere
    start: [223.83151656834238, 192.79632595180067, 2.5412028268027003]
    goal: [101.39634827080656, 10.636372789508574, 1.4675874649038905]
  - type: unicycle_first_order_0_sphere
    start: [143.4834701320098, 198.725267108376, -0.09151988825079771]
    goal: [163.4371053071179, 97.6891544958715, -1.5712468393106935]
  - type: unicycle_first_order_0_sphere
    start: [110.05330508819841, 146.9847754465295, 0.26152560017030124]
    goal: [115.73054473506166, 52.04145392686834, 1.7218048065437515]
  - type: unicycle_first_order_0_sphere
    start: [12.901509728053622, 35.46602312670022, -1.4033369924852248]
    goal: [115.16190281904514, 94.86832889199803, 2.598860526918669]
  - type: unicycle_first_order_0_sphere
    start: [8.983423084412058, 28.066545544151687, -0.39870958290189185]
    goal: [114.88957521777947, 6.405879249080573, -1.8825644544450773]
  - type: unicycle_first_order_0_sphere
    start: [186.31637955652505, 62.26191250649165, 0.6555567324025042]
    goal: [197.78311134960697, 95.85924515380171, -2.7151201111926735]
  - type: unicycle_first_order_0_sphere
    start: [70.1298607786526, 163.0521011851738, 0.05462660979333478]
    goal: [62.1807528690577, 158.18207579526128, -2.3581317078390525]
  - type: unicycle_first_order_0_sphere
    start: [188.09720810469622, 215.48844430372444, 0.3937054980230661]
    goal: [104.10505997110855, 93.332225416921, -1.3732658402197346]
  - type: unicycle_first_order_0_sphere
    start: [100.18152615215985, 5.353214067308825, -2.6557160264817243]
    goal: [128.27027183831044, 217.2518734756497, -1.3887694716717354]
  - type: unicycle_first_order_0_sphere
    start: [151.45092618561466, 84.5742258958831, 0.8204110201938071]
    goal: [179.03822509222158, 120.1968543113379, 2.5797600700010994]
  - type: unicycle_first_order_0_sphere
    start: [25.178389053224315, 62.66404448066493, -0.9820132977326463]
    goal: [100.08642284107334, 20.008528117531448, 1.3014816586545352]
  - type: unicycle_first_order_0_sphere
    start: [40.02260240915072, 41.55315765929922, 2.7001139771495852]
    goal: [61.30006113057561, 40.079251190289305, -3.024588892337701]
  - type: unicycle_first_order_0_sphere
    start: [122.725614477448, 36.553208992138046, 0.07536319035911143]
    goal: [43.39318549045432, 172.04255132698728, 2.9550843014480606]
  - type: unicycle_first_order_0_sphere
    start: [116.3988789571614, 206.1554824172222, 0.039895885189621616]
    goal: [129.9816462572124, 180.3365718416523, -0.008315178289569403]
  - type: unicycle_first_order_0_sphere
    start: [135.79306548596122, 87.93248446321131, -2.5045293893056444]
    goal: [193.19686536478787, 51.07844646586508, 3.1259271041615104]
  - type: unicycle_first_order_0_sphere
    start: [70.25589677355327, 75.8839561426252, 2.2885195082863916]
    goal: [29.436359149369, 204.9782944199267, -1.820438832502796]
  - type: unicycle_first_order_0_sphere
    start: [69.41244867405852, 223.4502462703152, -2.6210936757430323]
    goal: [67.53834425269248, 104.53291873977857, 0.3890465025274161]
  - type: unicycle_first_order_0_sphere
    start: [221.49698623105223, 55.42690187937487, 2.433556532783718]
    goal: [32.1153422863622, 106.10401771173727, 2.817306619806706]
  - type: unicycle_first_order_0_sphere
    start: [174.33043063059395, 31.394552629311534, 0.9732528182705726]
    goal: [219.90206354090074, 85.4097019789324, -2.6495874157263075]
  - type: unicycle_first_order_0_sphere
    start: [113.3624054586447, 170.82130306312774, -2.6564934373098747]
    goal: [165.6336515283473, 195.6217821029969, 2.111456971191773]
  - type: unicycle_first_order_0_sphere
    start: [212.3067074761549, 228.1300364849969, 0.4079675160068583]
    goal: [205.1908206301015, 183.58292759813486, 0.6893607500829719]
  - type: unicycle_first_order_0_sphere
    start: [52.73555334284583, 194.229098140281, 0.6046371542452098]
    goal: [15.47100565789425, 101.0190529235885, 2.154728407581107]
  - type: unicycle_first_order_0_sphere
    start: [112.7536354181933, 209.03387137537882, 1.9361924908081631]
    goal: [84.13184523810895, 116.30191149709917, 0.516626271853033]
  - type: unicycle_first_order_0_sphere
    start: [50.245876192418194, 110.57084849224404, 0.22777475898363875]
    goal: [230.02898051301239, 150.5501472394233, 0.003056243236419398]
  - type: unicycle_first_order_0_sphere
    start: [68.79000468208244, 5.3487038412743235, 2.075789638183358]
    goal: [139.4918385169267, 120.79209670362611, 1.082310521715101]
  - type: unicycle_first_order_0_sphere
    start: [231.51575218251844, 200.4016396989342, -3.0821038927425373]
    goal: [207.34117900456803, 169.6754846784693, 1.8309898979806363]
  - type: unicycle_first_order_0_sphere
    start: [41.47981607526561, 144.2069106945382, 1.07654217285834]
    goal: [77.66894324589153, 219.26447108361586, -0.7304548417712309]
  - type: unicycle_first_order_0_sphere
    start: [83.15810826569276, 215.18204910950868, -0.016742063756136627]
    goal: [188.40307458119875, 217.0817411837262, 0.5070286180005188]
  - type: unicycle_first_order_0_sphere
    start: [100.48487729692657, 230.39888754455245, 2.0870158004808363]
    goal: [23.7624148661353, 82.791872324515, -1.3835723420400445]
  - type: unicycle_first_order_0_sphere
    start: [8.644322373798902, 142.48054213031406, -2.4162348131989417]
    goal: [189.93885917608395, 148.91854775579472, 1.7887078524140474]
  - type: unicycle_first_order_0_sphere
    start: [225.84387836863257, 135.2567454758998, -1.5711917028339206]
    goal: [167.36473157007543, 26.599316658699234, 0.8212104982779498]
  - type: unicycle_first_order_0_sphere
    start: [101.24743692158545, 226.71349553963614, 1.1622950857937981]
    goal: [107.17164670377076, 74.27302781106461, 0.37946809811662474]
  - type: unicycle_first_order_0_sphere
    start: [160.19474630809893, 25.84693264496458, 0.1555995931948675]
    goal: [22.20628420362073, 229.27594867515435, -0.9990994889162179]
  - type: unicycle_first_order_0_sphere
    start: [137.03293004394504, 77.26210463336525, -3.133244172675903]
    goal: [39.5665437641998, 45.16143991162064, 2.580707343987937]
  - type: unicycle_first_order_0_sphere
    start: [101.71707222241929, 139.23033701515538, 2.502027263783683]
    goal: [2.4603436620944237, 22.933282199288847, -2.9653779699127156]
  - type: unicycle_first_order_0_sphere
    start: [136.44060360035405, 29.71964289948139, -0.09314301200473762]
    goal: [56.70073273695074, 88.17595047734781, 2.3620632091874976]
  - type: unicycle_first_order_0_sphere
    start: [80.86890849863825, 42.38716915705048, 0.762171734430797]
    goal: [76.81216178804193, 123.4035083996718, 1.0571902519883105]
  - type: unicycle_first_order_0_sphere
    start: [196.94054726025186, 169.11955623162615, 1.8881789022584083]
    goal: [95.4845100928481, 23.717870417750763, -1.4954713320197868]
  - type: unicycle_first_order_0_sphere
    start: [110.53144509448232, 195.10245683548249, 3.026649820314274]
    goal: [132.52072823991537, 82.53159528417194, 0.8903526155265489]
  - type: unicycle_first_order_0_sphere
    start: [124.05013269464176, 176.75902088668025, -1.4116676690051677]
    goal: [206.0573919125804, 27.3585342627115, 3.0079144800021]
  - type: unicycle_first_order_0_sphere
    start: [4.039748518288709, 183.41442658118086, 0.12964427854764438]
    goal: [211.7760261592927, 94.63612006732383, -1.0558407358848694]
  - type: unicycle_first_order_0_sphere
    start: [66.73277879389998, 62.17744267696237, -0.5420128944153406]
    goal: [37.086317969293034, 121.30396179947448, -1.448807820846029]
  - type: unicycle_first_order_0_sphere
    start: [33.00613789714415, 222.89324376211388, -1.0703671484118389]
    goal: [32.13577713234108, 35.2958461111719, 1.8041662795310254]
  - type: unicycle_first_order_0_sphere
    start: [76.41247392202611, 9.302463501631287, 2.6006813875964436]
    goal: [195.10801738447378, 137.99975051709004, -1.3593674857113631]
  - type: unicycle_first_order_0_sphere
    start: [178.40935327559615, 186.75656811971493, 0.32092033614790116]
    goal: [107.31954665360212, 209.67044844892786, 1.492353530121945]
  - type: unicycle_first_order_0_sphere
    start: [125.33281970851029, 129.90404768903423, 2.192756629506107]
    goal: [231.24106741562406, 232.81892340311876, 1.0871017591894265]
  - type: unicycle_first_order_0_sphere
    start: [229.22218159960758, 196.74578430286093, -2.4080016165308327]
    goal: [129.0900839274245, 136.8882912358565, -1.4918910754856416]
  - type: unicycle_first_order_0_sphere
    start: [69.32950691541359, 131.6467771111749, 2.946193877443119]
    goal: [156.02448978356477, 82.5000568099081, -0.036943760027085215]
  - type: unicycle_first_order_0_sphere
    start: [51.63963542170914, 89.16906611390651, 1.606147010668269]
    goal: [208.98596201227832, 111.19473782972335, 2.7573818339619267]
  - type: unicycle_first_order_0_sphere
    start: [171.65159000987768, 68.27493592058865, 0.49513768021584514]
    goal: [155.0137776772049, 125.97166345181228, -1.0644517089515442]
  - type: unicycle_first_order_0_sphere
    start: [198.7300535547966, 43.544984246053644, 0.17696352755094047]
    goal: [80.41462085827885, 225.04166289818846, -1.4698499600420492]
  - type: unicycle_first_order_0_sphere
    start: [127.220332917367, 205.85402100582388, -0.12450736490387238]
    goal: [81.4351488018961, 154.714157726717, -2.0999939874943006]
  - type: unicycle_first_order_0_sphere
    start: [2.83486580583623, 78.22861937633445, 1.6556377958299082]
    goal: [110.52424143966353, 209.19213395064014, -0.013550690827633272]
  - type: unicycle_first_order_0_sphere
    start: [122.73795940704028, 0.9280328866329216, 2.6847645033188536]
    goal: [201.14211607609428, 69.16058357811795, -2.452299484612592]
  - type: unicycle_first_order_0_sphere
    start: [170.79925761673903, 131.94617596471474, 2.6633105070270418]
    goal: [98.02764071572969, 69.38802137463713, 2.677565978996741]
  - type: unicycle_first_order_0_sphere
    start: [220.16038644408061, 84.16956747167079, -0.45268594222069236]
    goal: [210.77609019227674, 164.89475087771004, -1.739372494931693]
  - type: unicycle_first_order_0_sphere
    start: [181.56516541388822, 6.705197762157126, 1.0778560466868692]
    goal: [57.82467703660417, 131.0538027281744, 1.1042462261812735]
  - type: unicycle_first_order_0_sphere
    start: [75.81902080555584, 108.41810613508206, 0.8890355100429872]
    goal: [153.5686791661963, 4.684721970525806, 0.22025667610178168]
  - type: unicycle_first_order_0_sphere
    start: [167.07470930728007, 85.21113570700119, -1.169015700411896]
    goal: [103.74157846713932, 9.580118768959707, 2.601611668389655]
  - type: unicycle_first_order_0_sphere
    start: [81.86239366713181, 116.88530750926282, 0.33889881780318376]
    goal: [204.42287864438953, 161.93042608974966, 2.3891974417351465]
  - type: unicycle_first_order_0_sphere
    start: [128.77566313308168, 176.40951751510337, 0.8906073473861147]
    goal: [82.13959189682639, 101.86535411214757, 0.37255848992915963]
  - type: unicycle_first_order_0_sphere
    start: [220.10116509092177, 61.66238291469668, 2.0045372980274285]
    goal: [22.851325807630722, 222.29706686208328, -0.10445119924679469]
  - type: unicycle_first_order_0_sphere
    start: [119.22434939004386, 43.73473426842907, -1.3443924748520526]
    goal: [107.811199051057, 159.58269883924203, 1.7716502565179475]
  - type: unicycle_first_order_0_sphere
    start: [55.25628813685358, 192.38026295845734, 0.5696599607356085]
    goal: [130.08776657095123, 203.11903926621088, 0.04243050001572213]
  - type: unicycle_first_order_0_sphere
    start: [144.46300025538272, 213.88298449400696, 0.6596999558913388]
    goal: [139.85480361264186, 47.679660365689806, 2.522023683773434]
  - type: unicycle_first_order_0_sphere
    start: [150.61898102694198, 190.3752512486799, -2.2246317355398397]
    goal: [56.97149346002476, 229.70569660859218, 0.9365579516498972]
  - type: unicycle_first_order_0_sphere
    start: [126.84393654093186, 99.86743909451413, 3.129789307377279]
    goal: [166.04371898142313, 85.42496211501971, -0.243233177927471]
  - type: unicycle_first_order_0_sphere
    start: [162.98014888158534, 120.82941037592546, 1.7834639320594095]
    goal: [215.87053079432096, 130.26038112776277, 0.6469238054884494]
  - type: unicycle_first_order_0_sphere
    start: [161.13337883994137, 98.04903942469582, 1.9191382793107934]
    goal: [89.77847690899986, 98.94159126383515, 1.4630566286883573]
  - type: unicycle_first_order_0_sphere
    start: [67.44353555534704, 1.4970108407163345, 1.0789866698317923]
    goal: [160.90444566691406, 156.83442297497214, 2.0039530191169774]
  - type: unicycle_first_order_0_sphere
    start: [152.08755078798075, 203.97073707031677, 1.005255658567748]
    goal: [230.7679095548889, 109.76955081223944, -1.2466979207313726]
  - type: unicycle_first_order_0_sphere
    start: [83.44523796127544, 70.17142842036714, 2.9802701265582723]
    goal: [35.40774189385632, 152.12504644310627, -2.6663361355261226]
  - type: unicycle_first_order_0_sphere
    start: [160.6673962130629, 87.16624975700324, 2.0498128170540557]
    goal: [124.46524515872011, 46.26757288369769, 0.4908286367814787]
  - type: unicycle_first_order_0_sphere
    start: [0.6566896778056015, 22.682269930859214, -2.6628917261574028]
    goal: [50.143905094104326, 52.9786470899366, -2.2164666228205303]
  - type: unicycle_first_order_0_sphere
    start: [145.9313761256527, 7.707516139010609, 0.5646639629401538]
    goal: [226.4070199601255, 138.38206722230726, 0.13705137618725072]
  - type: unicycle_first_order_0_sphere
    start: [192.7384646530679, 2.324318360365308, 2.0478104594686846]
    goal: [130.02119099904678, 146.40238269858804, -1.5328730338036682]
  - type: unicycle_first_order_0_sphere
    start: [34.551295023260245, 9.582236908705237, 3.1029917998210257]
    goal: [156.87501079747267, 59.23664019706158, 1.7800346944142644]
  - type: unicycle_first_order_0_sphere
    start: [13.7140848483463, 26.451618086604537, 1.677171095989146]
    goal: [227.87670691313895, 115.16463230615977, -0.6889681082562462]
  - type: unicycle_first_order_0_sphere
    start: [5.962202928415571, 178.42119696097072, -0.7981356863765798]
    goal: [147.88847551267057, 42.61088322386947, 0.36624894451750833]
  - type: unicycle_first_order_0_sphere
    start: [174.9996032302375, 229.39426554673005, -2.6689705659260223]
    goal: [70.10633345274336, 179.21556088520197, -1.18552143842286]
  - type: unicycle_first_order_0_sphere
    start: [53.61028183604929, 99.19825846700064, 1.2711836314077747]
    goal: [209.29342763383096, 10.315853022937903, 2.997822598764049]
  - type: unicycle_first_order_0_sphere
    start: [232.9368191453864, 51.59376786564768, -0.28785872654073774]
    goal: [157.40458484156866, 224.31330080523097, 2.8018130962030376]
  - type: unicycle_first_order_0_sphere
    start: [203.15623223966284, 113.77679935368127, -2.084349959275233]
    goal: [105.55696696370168, 187.28779739095873, 1.5695506470293372]
  - type: unicycle_first_order_0_sphere
    start: [71.96281401836943, 40.57535912330293, -2.016993515237532]
    goal: [231.7082080491427, 189.00370499412656, -0.12154168426276701]
  - type: unicycle_first_order_0_sphere
    start: [164.7186957726339, 225.9569508128907, 2.9827353707255106]
    goal: [9.953467243604619, 139.88586182873777, -3.0888905216761677]
  - type: unicycle_first_order_0_sphere
    start: [51.098601333764606, 205.17057492686953, 2.952733184745651]
    goal: [201.02011183986025, 81.41572125283179, -0.894044990442108]
  - type: unicycle_first_order_0_sphere
    start: [102.37533199225325, 16.40904025934383, -2.2907206482630347]
    goal: [57.10891733094529, 216.90953621232174, 0.10852992866966726]
  - type: unicycle_first_order_0_sphere
    start: [177.7972294466688, 184.1435660498592, 1.1665842481067878]
    goal: [198.55610585301974, 63.36152897279471, 0.4245676062207151]
  - type: unicycle_first_order_0_sphere
    start: [133.68804288089473, 22.23002860384911, 1.745625989784144]
    goal: [32.154505154992556, 224.37193842369265, 0.8182672509080602]
  - type: unicycle_first_order_0_sphere
    start: [72.723801521357, 64.15514861508977, -2.894384488023422]
    goal: [36.37087610268282, 108.92947133573782, 1.806325794383767]
  - type: unicycle_first_order_0_sphere
    start: [108.9103592766886, 37.00409989037031, -2.6907437847187987]
    goal: [192.91024516399472, 52.319437561671734, -1.2220150749913719]
  - type: unicycle_first_order_0_sphere
    start: [171.6613562656209, 103.46796735906013, 3.0839535328763157]
    goal: [220.88292354480302, 217.10400336022337, 1.1522394000173453]
  - type: unicycle_first_order_0_sphere
    start: [65.09669390836495, 20.48812903156859, 1.274382462065848]
    goal: [32.13308337280879, 148.79447614826842, -1.4745016215652633]
  - type: unicycle_first_order_0_sphere
    start: [148.85962944985687, 35.85619995244512, 0.501282528678018]
    goal: [40.67050135443066, 21.98141801790845, 0.8296187183277071]
  - type: unicycle_first_order_0_sphere
    start: [61.703145137329294, 63.39793716633265, 3.0630515925711768]
    goal: [143.40069629301104, 6.903906564933761, -1.0323358839838317]
  - type: unicycle_first_order_0_sphere
    start: [17.789618881893617, 58.20033659509187, 3.070373106533995]
    goal: [151.59800146139392, 102.66744916583406, -0.0857491219342652]
  - type: unicycle_first_order_0_sphere
    start: [223.91312716325467, 198.0983026460068, 0.7336950901748178]
    goal: [93.18568219120294, 14.62088057861941, 2.0393250101691525]
  - type: unicycle_first_order_0_sphere
    start: [32.553881678187444, 78.80430127112366, 3.037011332865891]
    goal: [96.86501572266391, 89.3783368738963, -2.8359541030972]
  - type: unicycle_first_order_0_sphere
    start: [106.39867262175589, 135.31488201518562, -0.7257225166276693]
    goal: [104.24729110163521, 114.08296686785003, 2.220729149321361]
  - type: unicycle_first_order_0_sphere
    start: [203.8037409636994, 71.62772518256376, -2.4780659359756196]
    goal: [213.26910531450108, 222.72327947982168, 3.0413163617270236]
  - type: unicycle_first_order_0_sphere
    start: [84.67131836143321, 46.46015096488859, 1.0565213317115028]
    goal: [219.32396707641738, 232.93242261853362, 1.298618630922924]
  - type: unicycle_first_order_0_sphere
    start: [98.91522700308029, 119.49143359313106, -3.112592142150165]
    goal: [117.14025160388665, 129.50575429750413, -0.6933332416961662]
  - type: unicycle_first_order_0_sphere
    start: [142.7075828780252, 131.42892095669836, -1.6976141269810727]
    goal: [44.49598602132592, 205.3941230396802, 1.1729223314219235]
  - type: unicycle_first_order_0_sphere
    start: [36.54118232134431, 99.96502040167795, -1.210086548982779]
    goal: [63.14476909810258, 197.95073733068557, -1.024452217360957]
  - type: unicycle_first_order_0_sphere
    start: [41.419448260631285, 40.15659383630764, -1.0981582607415548]
    goal: [168.16140452511155, 83.42844601775548, 2.0812363006833046]
  - type: unicycle_first_order_0_sphere
    start: [170.22644197269366, 144.32908669950677, 2.774486937471851]
    goal: [46.4149995754353, 26.267911181417894, 0.2733928306764297]
  - type: unicycle_first_order_0_sphere
    start: [87.05115946750114, 77.10099615062691, 1.8373114251519942]
    goal: [150.1043655230418, 86.02201327163853, 1.1803124382114198]
  - type: unicycle_first_order_0_sphere
    start: [62.29635515577453, 218.02461371418585, -0.6923554886817054]
    goal: [169.0278349999162, 220.05587892147096, 0.7049533338114444]
  - type: unicycle_first_order_0_sphere
    start: [49.45989811336212, 24.84813798883625, 2.2727582561393342]
    goal: [113.15563798873566, 126.17539838696297, 1.7363996225664522]
  - type: unicycle_first_order_0_sphere
    start: [193.19198262434773, 26.427673939090887, -1.3086385894187882]
    goal: [134.80659300630055, 75.93372283735124, 0.4144317896504943]
  - type: unicycle_first_order_0_sphere
    start: [118.92291725233595, 88.88717249314558, 1.282417173020571]
    goal: [69.61372557504578, 127.72462396880454, -2.1864039648497275]
  - type: unicycle_first_order_0_sphere
    start: [127.36706424085321, 67.4497673235664, -2.1594738391211585]
    goal: [225.79758229948965, 152.0322092980002, 0.25305870128323615]
  - type: unicycle_first_order_0_sphere
    start: [228.47605595801036, 171.84298981283388, 2.6682681030771445]
    goal: [66.43429417909415, 114.28586259713907, -2.5616516917774663]
  - type: unicycle_first_order_0_sphere
    start: [92.80063895863054, 184.1140627551204, -1.0955095714064926]
    goal: [4.606057727758824, 132.1159627412253, -2.190308078337193]
  - type: unicycle_first_order_0_sphere
    start: [155.89340703464475, 209.86408255182255, -1.9928969959150908]
    goal: [103.69308416364922, 3.8575838790766475, -2.546703749682772]
  - type: unicycle_first_order_0_sphere
    start: [120.41463524921669, 58.969351854176985, -0.08384919703398896]
    goal: [137.203676452491, 165.88903368464335, 2.862845916920933]
  - type: unicycle_first_order_0_sphere
    start: [99.32637896375924, 202.66841482498836, 1.3802217665277894]
    goal: [114.29548120986054, 2.4639228989854725, 1.2302466734107913]
  - type: unicycle_first_order_0_sphere
    start: [38.142144538143846, 13.551906639700523, -0.10968380050000848]
    goal: [59.069264942701814, 189.3691137710503, 2.1406424068083005]
  - type: unicycle_first_order_0_sphere
    start: [4.464477570805388, 30.80928323981994, 1.8982752551743722]
    goal: [190.10189330682064, 172.29454709343293, -0.09729183961844123]
  - type: unicycle_first_order_0_sphere
    start: [176.57542388591415, 48.40023822406305, -2.3279276947640994]
    goal: [174.0845227993491, 167.92078975270377, -0.99922735445936]
  - type: unicycle_first_order_0_sphere
    start: [138.39397769964043, 30.08818187738023, 2.796704023949986]
    goal: [65.82319961029778, 183.9729428590896, 2.1076014553675364]
  - type: unicycle_first_order_0_sphere
    start: [35.06056314083044, 210.28218838778517, 3.1370098429839253]
    goal: [25.378278479857155, 112.3343340740259, 3.0202821358661565]
  - type: unicycle_first_order_0_sphere
    start: [134.04236307132356, 192.0347622508184, 3.0658532492797477]
    goal: [205.1687462324176, 154.57441049840932, -0.714904281915246]
  - type: unicycle_first_order_0_sphere
    start: [64.74454776366984, 18.99810272031739, -0.698700082783795]
    goal: [226.21723377960828, 161.16940575316573, 3.096709601970357]
  - type: unicycle_first_order_0_sphere
    start: [181.0521604786804, 86.14285715960173, -1.6925177612603193]
    goal: [14.74568799337124, 157.65490590374176, -0.7917798008060548]
  - type: unicycle_first_order_0_sphere
    start: [101.5005760878997, 181.70260903996933, -0.4761787871663943]
    goal: [69.37031362249363, 118.92101635611645, 1.2144410884825634]
  - type: unicycle_first_order_0_sphere
    start: [97.27117512155182, 3.684100063726514, -0.20095965934488325]
    goal: [210.50132746632698, 87.70352226764948, -1.8331607546139805]
  - type: unicycle_first_order_0_sphere
    start: [2.11592317896033, 48.0172357991336, 0.5991788533642803]
    goal: [194.64118703106976, 77.48422806750551, 0.5091688995017059]
  - type: unicycle_first_order_0_sphere
    start: [50.937899692049605, 38.10047790407899, -2.3353176939291402]
    goal: [92.10091956902643, 180.87942710772793, 1.5435839329211793]
  - type: unicycle_first_order_0_sphere
    start: [45.71424897071578, 24.535864569382024, 1.6187711550732793]
    goal: [112.46487438371275, 216.30509314044912, 1.915892477281174]
  - type: unicycle_first_order_0_sphere
    start: [166.47570187754366, 3.2202687885180894, 1.1176862869189241]
    goal: [229.37569941427225, 7.760928874257073, 2.304994635495116]
  - type: unicycle_first_order_0_sphere
    start: [89.74408315064137, 178.26453526254107, -1.7193310632800003]
    goal: [124.11667277423324, 117.14208608027582, 3.078589429136838]
  - type: unicycle_first_order_0_sphere
    start: [225.54084525998158, 204.88159739023786, -0.00018757347501985322]
    goal: [229.79364002008472, 173.09344127370883, 1.3846899178191023]
  - type: unicycle_first_order_0_sphere
    start: [64.69013545918203, 8.885497509773286, -1.405584274878792]
    goal: [131.20864607479663, 137.17404381891237, -1.868974681670371]
  - type: unicycle_first_order_0_sphere
    start: [78.057403602048, 74.76671724476536, -0.8436642275126931]
    goal: [143.90776193799206, 210.74134457364036, -2.9959294861261614]
  - type: unicycle_first_order_0_sphere
    start: [29.75746244991247, 187.23584135622275, 2.1760561011342574]
    goal: [94.44842069861986, 183.15959779740746, 0.0014200818400040838]
  - type: unicycle_first_order_0_sphere
    start: [55.49873862675386, 34.44118381228249, -2.19880597206905]
    goal: [211.67757859864614, 34.50767234192973, -2.977746598584866]
  - type: unicycle_first_order_0_sphere
    start: [208.43708095427053, 98.89574312785136, -0.9853131959720534]
    goal: [186.43492410267365, 70.40124299470546, 1.660938898199448]
  - type: unicycle_first_order_0_sphere
    start: [89.99225692536496, 214.88848001303154, 0.3099233992933006]
    goal: [150.0080602131307, 51.29270344195777, -0.2395081192487165]
  - type: unicycle_first_order_0_sphere
    start: [153.61030090104023, 52.04210878831385, -0.7992375271760066]
    goal: [68.55564391523583, 123.63443061797999, 0.3323672659384642]
  - type: unicycle_first_order_0_sphere
    start: [193.88527408774883, 138.1727280362947, -1.215488222106922]
    goal: [101.24544223699046, 145.30305867548157, 1.9149088518851896]
  - type: unicycle_first_order_0_sphere
    start: [133.33106239307074, 99.91928538438695, -2.5535241292976814]
    goal: [222.53642643069642, 124.30225853477849, -1.3496745509806112]
  - type: unicycle_first_order_0_sphere
    start: [119.52784860517583, 146.2274834082046, -2.7506066460359877]
    goal: [58.93083707262381, 209.46195762682504, 1.265299225835955]
  - type: unicycle_first_order_0_sphere
    start: [159.57588360905177, 125.86133475873564, -2.2856971553896255]
    goal: [60.60607085976761, 1.3296745904489036, 1.2544173854079688]
  - type: unicycle_first_order_0_sphere
    start: [145.32130625773, 183.41676013612386, -1.4397876402045775]
    goal: [206.8885883927635, 119.49641541747818, 1.153680030664634]
  - type: unicycle_first_order_0_sphere
    start: [199.06167395131024, 125.74529601494403, 0.4959323329600642]
    goal: [115.16343035792337, 10.638834680716338, -0.4081270278451856]
  - type: unicycle_first_order_0_sphere
    start: [195.6032115645334, 184.17460029829758, -2.32825064939074]
    goal: [79.78164750522353, 185.53010535849825, 2.9420085188166922]
  - type: unicycle_first_order_0_sphere
    start: [68.08489169432482, 73.22877374029224, -0.9827501643491652]
    goal: [224.65734518341955, 78.9620335198326, 2.2917957148099983]
  - type: unicycle_first_order_0_sphere
    start: [193.5573805297444, 127.6222133524933, -0.6833553331167517]
    goal: [190.6650299490549, 209.33265116586065, 2.4036373480837625]
  - type: unicycle_first_order_0_sphere
    start: [229.53031863493214, 175.9756379232772, -2.82993517940996]
    goal: [229.58215069157714, 220.14851227103108, -2.615375180719643]
  - type: unicycle_first_order_0_sphere
    start: [27.66994562580633, 135.7774752094438, -1.8080146059789182]
    goal: [45.17005417596124, 95.55274784222256, 1.4476083347440118]
  - type: unicycle_first_order_0_sphere
    start: [187.25965045703055, 51.27656314666786, -2.3875330012865916]
    goal: [188.03878458748093, 137.59259288083692, -0.8395834652366436]
  - type: unicycle_first_order_0_sphere
    start: [108.7696310788237, 41.5599792629024, -0.8909114748287257]
    goal: [48.030476672295485, 137.49764708712738, -1.8579019613340841]
  - type: unicycle_first_order_0_sphere
    start: [88.87457214205963, 57.414450434865486, -0.38434357367219274]
    goal: [126.77458024009529, 193.27545339958965, -3.0639704770825675]
  - type: unicycle_first_order_0_sphere
    start: [205.23513891933996, 116.01660730873833, -0.42292422344534764]
    goal: [139.29979296257713, 117.83493811802975, -1.5925539455752353]
  - type: unicycle_first_order_0_sphere
    start: [162.9555598603893, 215.53665699713875, 1.3988513929865798]
    goal: [11.475035028180367, 144.0361871002737, 1.0133451619199976]
  - type: unicycle_first_order_0_sphere
    start: [53.81712268796369, 199.82315375111958, -1.359238422240471]
    goal: [126.08418253722843, 143.1967836922365, -1.8789180506756042]
  - type: unicycle_first_order_0_sphere
    start: [116.31391654710183, 91.48260821590932, 2.4233237288363805]
    goal: [131.88977940089632, 190.47422438155405, 2.025152911317196]
  - type: unicycle_first_order_0_sphere
    start: [170.38517671330595, 207.81977997119415, 2.005475740824921]
    goal: [162.0635674432963, 202.1692719819527, 1.900552520347662]
  - type: unicycle_first_order_0_sphere
    start: [222.66257557356965, 194.20289549118706, -1.3233184921233527]
    goal: [10.709118965377124, 83.04463880317668, 0.39029527334940184]
  - type: unicycle_first_order_0_sphere
    start: [230.8570132040666, 133.76216032156665, 2.9099671065568122]
    goal: [116.71706154159881, 80.59254598591971, 2.725047229858066]
  - type: unicycle_first_order_0_sphere
    start: [83.87945288357015, 85.91872521853789, -1.291414675759524]
    goal: [52.983417792003166, 214.2405615767615, 0.6183094060243159]
  - type: unicycle_first_order_0_sphere
    start: [204.8580179748718, 65.86565107640833, -2.483764604636273]
    goal: [169.89853706274494, 208.9883977914023, 0.1112003033440514]
  - type: unicycle_first_order_0_sphere
    start: [220.70265936320376, 211.49889868010234, 2.124332372747994]
    goal: [64.02763731937705, 85.08835586768575, 1.8300768851235736]
  - type: unicycle_first_order_0_sphere
    start: [73.28423940380652, 9.46181483159261, -1.5101542457350545]
    goal: [151.74711827402308, 138.33379966831876, -1.0976015686539684]
  - type: unicycle_first_order_0_sphere
    start: [68.86028908745564, 103.78866404232164, 3.1013955639411996]
    goal: [46.61341697089465, 136.54114724243817, 0.9235719937463909]
  - type: unicycle_first_order_0_sphere
    start: [14.914704196659576, 37.47482138587539, -2.5775703992935886]
    goal: [215.22123933833262, 32.4234027014286, 0.2565064152447474]
  - type: unicycle_first_order_0_sphere
    start: [45.80081998644831, 146.353632352617, 0.46063876785274394]
    goal: [145.3512471374276, 29.4380887245868, 0.014731679975228396]
  - type: unicycle_first_order_0_sphere
    start: [151.68373732885698, 38.39491757623784, 0.9876210957863822]
    goal: [220.3506556907446, 19.71757255186016, 0.6810104289095311]
  - type: unicycle_first_order_0_sphere
    start: [227.7946705187591, 122.08188008417166, 0.6797524773811521]
    goal: [176.63902952286224, 34.31381921267877, 1.2795346759146087]
  - type: unicycle_first_order_0_sphere
    start: [19.694432527312983, 168.16071933153668, 0.5503476309001001]
    goal: [148.4185793987116, 150.3817311755955, -1.8608181807918225]
  - type: unicycle_first_order_0_sphere
    start: [231.3818656426303, 14.842073239352933, 0.15535353999084123]
    goal: [176.4257584602898, 64.63000042863203, 2.685027410871913]
  - type: unicycle_first_order_0_sphere
    start: [4.267010691773456, 152.21607544468247, -1.7263860662861243]
    goal: [4.044045639226952, 89.32484300053441, 1.59957328697804]
  - type: unicycle_first_order_0_sphere
    start: [92.04912422793153, 20.38557932294442, -2.715835004319513]
    goal: [56.76621533416374, 100.01705495684668, 2.9675763340462638]
  - type: unicycle_first_order_0_sphere
    start: [176.07436581041958, 194.61718814265038, 2.84740359747141]
    goal: [18.41482015588387, 154.28249957444828, -0.026531139064472686]
  - type: unicycle_first_order_0_sphere
    start: [227.75113101188285, 89.30221207962505, 0.6485695521081194]
    goal: [148.67592931053457, 51.78146180840355, -2.0616091399620635]
  - type: unicycle_first_order_0_sphere
    start: [49.94633738207899, 176.72621751033705, 0.6321335245134314]
    goal: [168.86928606399405, 112.29764141110213, 1.7197030204381596]
  - type: unicycle_first_order_0_sphere
    start: [14.485349439089646, 83.85327348797969, 0.567513476465094]
    goal: [23.988756929850087, 133.1350070226387, -1.6443557509428117]
  - type: unicycle_first_order_0_sphere
    start: [138.75052298515246, 104.93451534753507, -2.110579978134794]
    goal: [3.9276976609169267, 133.22982986946886, -0.6636755330364461]
  - type: unicycle_first_order_0_sphere
    start: [126.74523673539778, 35.23317583566609, 0.48334553682435955]
    goal: [104.3393864717562, 146.18103209750745, 2.513690513327541]
  - type: unicycle_first_order_0_sphere
    start: [96.78024773623605, 63.39230559071062, -0.5883706776554041]
    goal: [215.26865873737995, 25.8182618468474, -1.4677534691198548]
  - type: unicycle_first_order_0_sphere
    start: [117.78562429667627, 211.1280928674723, -1.2039366832870513]
    goal: [77.71012205676807, 229.44747910664643, -1.6927629953759462]
  - type: unicycle_first_order_0_sphere
    start: [185.78475325227146, 48.990028279484044, -3.1220383911731013]
    goal: [57.72528281035711, 117.10358414212162, 1.7156443824021776]
  - type: unicycle_first_order_0_sphere
    start: [112.53182072405178, 1.7322710858600598, 0.5924265960565918]
    goal: [111.85627337418163, 174.4295009807917, 3.1112248003956733]
  - type: unicycle_first_order_0_sphere
    start: [203.6283372291846, 94.75243763440483, -0.34563383808035786]
    goal: [189.44576490944547, 230.56911834109033, 0.14545380425286547]
  - type: unicycle_first_order_0_sphere
    start: [52.125583681914144, 96.96867011141464, 1.3133327148125487]
    goal: [181.79084722639456, 109.54005696926727, -2.6313752872685394]
  - type: unicycle_first_order_0_sphere
    start: [202.43966001218823, 74.75452076430506, 0.8747947748964711]
    goal: [163.54649613410973, 66.59803325287083, 0.9265264291101873]
  - type: unicycle_first_order_0_sphere
    start: [102.98508166704805, 87.68952384076812, 2.7643195205969766]
    goal: [119.79875829340106, 197.34763540564762, 1.287560093655089]
  - type: unicycle_first_order_0_sphere
    start: [31.62402423512467, 117.87604705620298, -1.9299124461744988]
    goal: [211.66107786252363, 197.87729257211393, 0.8445537343929352]
  - type: unicycle_first_order_0_sphere
    start: [17.112698589471496, 110.51547569284013, -0.993195759645709]
    goal: [90.61081249831248, 230.82598495434237, 2.4860478178700713]
  - type: unicycle_first_order_0_sphere
    start: [132.2501755055898, 184.59080088654704, 2.6624440496541393]
    goal: [159.91467600376595, 212.51908255567366, 0.9246027838219151]
  - type: unicycle_first_order_0_sphere
    start: [24.01477872933343, 64.41629862209076, 1.8956084313445452]
    goal: [26.37757131141845, 86.23836730059105, 1.9166743621815172]
  - type: unicycle_first_order_0_sphere
    start: [73.13274692101939, 213.63920287202583, -2.2413612876910114]
    goal: [127.94543386032862, 80.27331608522164, -0.05202614075825451]
  - type: unicycle_first_order_0_sphere
    start: [57.44111173060216, 106.58125702876487, -2.170049397796366]
    goal: [104.06914419107618, 38.61177513170385, 2.155694178204005]
  - type: unicycle_first_order_0_sphere
    start: [82.11190632736151, 186.98861047513188, -2.3057838281581082]
    goal: [194.019193667042, 136.57989194839786, 1.0002850285666218]
  - type: unicycle_first_order_0_sphere
    start: [198.6320738535195, 79.22537639458811, -0.9090523197738674]
    goal: [74.09786776442616, 146.79640723127613, -0.7682373596197727]
  - type: unicycle_first_order_0_sphere
    start: [0.7296044625894942, 171.64972515171138, 1.1585285501826856]
    goal: [189.5972764449946, 27.057392229885455, 1.930954064558402]
  - type: unicycle_first_order_0_sphere
    start: [52.75832593328007, 168.0225639785214, -2.2265289888761046]
    goal: [160.2000601823714, 173.83921074220825, 2.346096651236027]
  - type: unicycle_first_order_0_sphere
    start: [81.44415350962986, 182.7823680134045, -1.8629651056986367]
    goal: [154.85734632588282, 76.32951091091344, -2.0362093129321233]
  - type: unicycle_first_order_0_sphere
    start: [10.6934004787599, 229.082898891429, 1.2561692950290082]
    goal: [75.73903907136959, 149.1445813142956, 2.153091925463907]
  - type: unicycle_first_order_0_sphere
    start: [30.170085279416345, 116.56737126022522, 1.717408274023584]
    goal: [12.032733291491237, 155.85180830457622, 2.833718190401613]
  - type: unicycle_first_order_0_sphere
    start: [142.34020005803035, 134.15999551003583, -1.8094594497787586]
    goal: [110.70611278419456, 195.2343622669556, -2.3898630051920504]
  - type: unicycle_first_order_0_sphere
    start: [211.01450944657572, 143.7340082575787, 2.7530425835274484]
    goal: [164.7306828249635, 199.14711757243882, -2.10277320513257]
  - type: unicycle_first_order_0_sphere
    start: [27.724043474345944, 33.76107585957748, 1.5652748577945585]
    goal: [120.16834253801346, 0.8836005197185496, 1.0137462538198214]
  - type: unicycle_first_order_0_sphere
    start: [109.86390107745599, 232.8676904276934, -2.1172500186692544]
    goal: [104.87004261702366, 105.74171141802383, 2.2099525059967595]
  - type: unicycle_first_order_0_sphere
    start: [50.15934357932451, 3.7440952677340076, 0.24599017077329055]
    goal: [161.04418357229252, 9.070836300403803, -2.002412221064135]
  - type: unicycle_first_order_0_sphere
    start: [114.85688642962589, 114.47121124740254, -2.2878214262442382]
    goal: [14.598658932943936, 75.34412934123176, 1.1000110250004855]
  - type: unicycle_first_order_0_sphere
    start: [208.56645407634718, 182.88957895148022, -0.40578099873880946]
    goal: [97.74315198513457, 200.84230017164202, 1.5036758893423459]
  - type: unicycle_first_order_0_sphere
    start: [9.428505101997402, 149.0107565173584, 1.7170745401783831]
    goal: [164.52451220041164, 227.49001744852143, 2.3889214338506664]
  - type: unicycle_first_order_0_sphere
    start: [152.7862128025101, 75.1795752926255, 2.7716237673075854]
    goal: [195.40842717739534, 112.48417530335576, -0.9908106408039452]
  - type: unicycle_first_order_0_sphere
    start: [201.14844036720226, 157.8324163350074, -2.013666422499976]
    goal: [8.010201502045877, 126.3133300235645, -3.030370324944044]
  - type: unicycle_first_order_0_sphere
    start: [87.6421772774367, 153.02962644249143, -0.7250703905523923]
    goal: [199.80853672130277, 42.921534211467815, 3.090223515621033]
  - type: unicycle_first_order_0_sphere
    start: [100.58343401062977, 218.2031731344568, -0.3083526928610336]
    goal: [206.2062323434826, 158.29288654727407, 1.8135929719645327]
  - type: unicycle_first_order_0_sphere
    start: [198.6928648297869, 228.24840964837165, 2.2551257665969757]
    goal: [205.59133249593992, 181.1609823680434, 1.7490673377240444]
  - type: unicycle_first_order_0_sphere
    start: [108.56062917245103, 18.95691957728537, 2.282414394461508]
    goal: [145.85906396434203, 126.25435528836478, -1.9207492965288069]
  - type: unicycle_first_order_0_sphere
    start: [44.34786017394029, 191.4007906597211, 0.43169642419722143]
    goal: [168.28387782585085, 215.27771820013845, 2.6030507184202145]
  - type: unicycle_first_order_0_sphere
    start: [6.352231844508247, 187.63461767872545, -0.4793345081462279]
    goal: [226.08607037335864, 67.97923010083413, 1.1686837319702246]
  - type: unicycle_first_order_0_sphere
    start: [100.93026894677335, 199.99891699850554, 2.9959862814639218]
    goal: [47.05089793604772, 161.49561674636993, 2.090733204448502]
  - type: unicycle_first_order_0_sphere
    start: [175.57571460658207, 208.53376127742823, -1.9234834988437208]
    goal: [149.7914309241236, 105.2707492805425, -2.6473707917724933]
  - type: unicycle_first_order_0_sphere
    start: [1.9766361031639448, 122.8091905732491, 2.022862489566416]
    goal: [38.02499728647741, 221.4314721412722, -1.5257408583599987]
  - type: unicycle_first_order_0_sphere
    start: [143.44920886098305, 41.07649988479778, 1.1656250832996893]
    goal: [92.90824041492824, 142.78802133754343, 1.073913277471794]
  - type: unicycle_first_order_0_sphere
    start: [46.29222223535667, 115.72135375359736, -0.6828421481114235]
    goal: [109.35584426622526, 225.98623998785624, 2.0958387451707763]
  - type: unicycle_first_order_0_sphere
    start: [50.46965379490889, 21.415491972335953, -1.463251353798998]
    goal: [179.08379996852443, 160.0531840307484, -1.9095142697219745]
  - type: unicycle_first_order_0_sphere
    start: [118.25082834502693, 161.5207889663298, 2.12723504335204]
    goal: [34.18351704235015, 146.09681937342685, -1.3036472249797708]
  - type: unicycle_first_order_0_sphere
    start: [3.383708960347919, 192.06317025874327, 2.16275232543789]
    goal: [169.75825989424362, 188.78119169181846, 0.4922440194503208]
  - type: unicycle_first_order_0_sphere
    start: [162.77901200188066, 44.81933539118132, 0.318513239190378]
    goal: [178.92956531242874, 176.915669156654, -2.847057933952368]
  - type: unicycle_first_order_0_sphere
    start: [47.23405225834601, 168.82325320624776, 1.7114863622321996]
    goal: [28.657769240635673, 115.59081023111479, 2.667385872117764]
  - type: unicycle_first_order_0_sphere
    start: [11.731534653063452, 214.78331269400854, -2.4292383327894247]
    goal: [219.9728790161545, 23.157222879266488, -2.570414201944751]
  - type: unicycle_first_order_0_sphere
    start: [74.3744926985131, 225.7265626141849, -0.6601556922126819]
    goal: [228.26781062898962, 19.504168329497116, 3.047028785225991]
  - type: unicycle_first_order_0_sphere
    start: [64.47092643834873, 26.263258343104102, 0.4022704429818518]
    goal: [57.75052395315363, 110.6117897790804, 0.021020925674584134]
  - type: unicycle_first_order_0_sphere
    start: [204.41301825774516, 85.36785147865054, -0.7565762011277783]
    goal: [10.314627230918365, 213.6256532655898, -1.1696386959287035]
  - type: unicycle_first_order_0_sphere
    start: [120.77353664958231, 2.3994534549989703, 1.1573660371194574]
    goal: [86.1424179710669, 80.41859644599106, -2.7198769849502855]
  - type: unicycle_first_order_0_sphere
    start: [206.258430368631, 70.19406230503732, -0.08710740298115871]
    goal: [207.60471567727157, 179.197372526598, -2.0728976181614476]
  - type: unicycle_first_order_0_sphere
    start: [206.26784846019996, 163.90229530929722, -2.0426035118835477]
    goal: [202.32627436377746, 47.594905268227805, -2.0883571481394743]
  - type: unicycle_first_order_0_sphere
    start: [20.12363445506842, 190.4202851160777, -2.4969417873833146]
    goal: [19.031898182233927, 181.882790168225, -0.039676829598677354]
  - type: unicycle_first_order_0_sphere
    start: [44.58433700458245, 48.22546405695623, 2.955867579406183]
    goal: [217.6445251296159, 192.03721271300003, -2.8157334764285276]
  - type: unicycle_first_order_0_sphere
    start: [213.65331206638947, 170.53047777882307, -1.0269695657507847]
    goal: [164.70364984046077, 13.349995361230542, 0.4199674359229575]
  - type: unicycle_first_order_0_sphere
    start: [172.49681632842288, 206.17340516135746, 1.939742077877626]
    goal: [148.12611466897667, 79.7899887391651, -3.1286145198846214]
  - type: unicycle_first_order_0_sphere
    start: [92.92507230475607, 145.51540544748576, 0.5588638017117544]
    goal: [20.639181165859494, 191.03787439064087, -0.5258178661422597]
  - type: unicycle_first_order_0_sphere
    start: [109.48876255005025, 214.62308147491902, -0.7395250697835527]
    goal: [149.21433699626618, 128.89070681570823, 2.1626800739452694]
  - type: unicycle_first_order_0_sphere
    start: [170.43631564182968, 12.959047740116867, 2.207913233183887]
    goal: [104.31944294036859, 69.81459784865687, 1.267033739129836]
  - type: unicycle_first_order_0_sphere
    start: [2.080328740806169, 72.56840506096229, 2.8702797227382746]
    goal: [160.59476599106935, 5.674627528813423, 0.49407034858537235]
  - type: unicycle_first_order_0_sphere
    start: [182.1475909130607, 52.77152279928577, -2.9829556804552944]
    goal: [154.95581775798388, 144.87090230969764, 1.258303361176476]
  - type: unicycle_first_order_0_sphere
    start: [31.66580508488269, 43.917526762749496, -0.3231455604895084]
    goal: [185.26696945995724, 175.55085609435906, -0.28151916647408415]
  - type: unicycle_first_order_0_sphere
    start: [175.47472788560026, 6.354028309855, -0.05495523738368879]
    goal: [20.116622231076406, 208.20131294608433, -0.7215165188747492]
  - type: unicycle_first_order_0_sphere
    start: [195.58291424451392, 67.11867914596407, 1.2126635178314773]
    goal: [63.38450655109088, 78.62062830205032, -1.50490786565692]
  - type: unicycle_first_order_0_sphere
    start: [129.79234496186538, 143.66542535899254, -0.09285542923628975]
    goal: [80.42079970854601, 25.302185314939205, -2.2283436527299507]
  - type: unicycle_first_order_0_sphere
    start: [49.75055596058992, 190.28633676891664, -3.1286221691548177]
    goal: [193.6864718023855, 186.98975129535168, 2.3006961708612996]
  - type: unicycle_first_order_0_sphere
    start: [149.3275232669847, 149.99809075358982, 1.4511654529327878]
    goal: [203.2388549815033, 71.79575315426, -0.5910159133724164]
  - type: unicycle_first_order_0_sphere
    start: [194.69755639386997, 179.18850029059175, -2.4060169448490147]
    goal: [198.96526786210686, 197.97481111398872, 0.28959500378638836]
  - type: unicycle_first_order_0_sphere
    start: [5.836812457617195, 5.174818450579571, 1.0182188572141975]
    goal: [41.29037921005459, 37.14460782814234, 3.0096531708635004]
  - type: unicycle_first_order_0_sphere
    start: [61.51120223125877, 98.86415033288762, -0.8826440737570662]
    goal: [228.80486374772417, 96.20244158559714, -3.051925928244536]
  - type: unicycle_first_order_0_sphere
    start: [48.45162580918532, 206.51417928374514, -1.7142029678926107]
    goal: [95.0685552450862, 8.956169723739622, 0.7021713762457882]
  - type: unicycle_first_order_0_sphere
    start: [94.18169152001202, 8.398366272712678, -1.9281046299644706]
    goal: [26.64002607742773, 202.60043852263678, -1.9093385219988301]
  - type: unicycle_first_order_0_sphere
    start: [128.3802426385771, 95.52630227985735, -3.1160333773363345]
    goal: [206.81623561497778, 117.65794583925947, -0.32670035222086424]
  - type: unicycle_first_order_0_sphere
    start: [168.7431104035235, 96.08025823191684, 0.7096770538578108]
    goal: [105.80599785765425, 213.61755429952888, 1.6790608572298868]
  - type: unicycle_first_order_0_sphere
    start: [158.7119461655431, 49.948531678523715, -1.2958423409577067]
    goal: [58.8762098594485, 26.58698889258183, 0.11309313902946716]
  - type: unicycle_first_order_0_sphere
    start: [207.7810486896566, 89.28378070808354, 2.1387500423232426]
    goal: [178.53717576835012, 84.44938237143863, -0.8949691699627578]
  - type: unicycle_first_order_0_sphere
    start: [97.13688910379949, 226.55358297414764, -1.4025175986632943]
    goal: [50.747863914641435, 231.01619116475635, 0.044176619815611495]
  - type: unicycle_first_order_0_sphere
    start: [92.64173994565951, 33.54623717338343, -1.0022188041200701]
    goal: [189.09468436757868, 58.52282236263114, 0.25846956236287877]
  - type: unicycle_first_order_0_sphere
    start: [13.867790907832209, 230.82078470041756, 0.49147405101423436]
    goal: [69.39786332395086, 26.196269047512477, 0.4312601289551372]
  - type: unicycle_first_order_0_sphere
    start: [225.78176989124088, 34.77882973285778, -1.8289309006938859]
    goal: [211.98530679521804, 223.98206957257494, -0.6035039551586157]
  - type: unicycle_first_order_0_sphere
    start: [15.216122473258038, 166.78503435478692, 1.2463452631740282]
    goal: [173.64430203514945, 144.52341590322766, -2.3848413172411314]
  - type: unicycle_first_order_0_sphere
    start: [168.89962110506673, 202.24723641565316, 2.0517516076765947]
    goal: [146.58186602620052, 228.41735359241838, 1.3334847511716275]
  - type: unicycle_first_order_0_sphere
    start: [63.270373697919084, 91.65642450685739, -2.5561238072236727]
    goal: [199.91169538609086, 55.44367373440054, -0.8498924608208376]
  - type: unicycle_first_order_0_sphere
    start: [26.045153584421833, 179.46606271198047, -0.043805918933477184]
    goal: [57.28881166029143, 141.23448730224337, -0.6654494267302331]
  - type: unicycle_first_order_0_sphere
    start: [155.8735857977905, 144.18380368804665, 1.8447937736405384]
    goal: [205.54541074184735, 144.7295078326124, 1.7129439426682929]
  - type: unicycle_first_order_0_sphere
    start: [64.56431380627046, 15.176125471269144, -2.7655808026111988]
    goal: [114.81648432812867, 117.24157727826284, -2.7528430575442013]
  - type: unicycle_first_order_0_sphere
    start: [50.63806266455711, 131.07126792248474, 2.6810870996681304]
    goal: [219.9954641588775, 222.68930525926595, 0.9391873567296196]
  - type: unicycle_first_order_0_sphere
    start: [199.08265112446853, 192.4551203224608, -2.932270481929112]
    goal: [91.96228635162839, 151.13228795600867, -0.8477910095751859]
  - type: unicycle_first_order_0_sphere
    start: [169.08569775371473, 192.82545336103212, 0.1335772814720877]
    goal: [121.529049785861, 69.05087209925267, 1.5023447959288383]
  - type: unicycle_first_order_0_sphere
    start: [194.20042353366367, 27.16640103603521, 2.1328026249480416]
    goal: [88.02704714179193, 181.03324827176098, 0.28061285049137075]
  - type: unicycle_first_order_0_sphere
    start: [8.186764441731844, 226.90924353094238, 1.8188152071857457]
    goal: [232.32644031578397, 96.85950960613344, -0.509996806688831]
  - type: unicycle_first_order_0_sphere
    start: [39.79910411677316, 134.4075005580587, 2.3908404470310796]
    goal: [136.94952584983128, 156.88564414949562, 2.909911459263504]
  - type: unicycle_first_order_0_sphere
    start: [153.12318343469443, 97.225855016778, -0.9332840184437168]
    goal: [12.303043576821421, 122.49610454797762, -0.6756208297952484]
  - type: unicycle_first_order_0_sphere
    start: [19.166726265845746, 32.79284491722056, -2.492383552067115]
    goal: [124.62064491300677, 81.02732471379802, -2.164817638393096]
  - type: unicycle_first_order_0_sphere
    start: [107.1009491924661, 108.34346762913498, 0.7138708957709832]
    goal: [177.43160082708494, 135.45067927860168, 2.0311111731279645]
  - type: unicycle_first_order_0_sphere
    start: [167.49046008089607, 107.66949750507237, -2.211929880856255]
    goal: [91.9164714768898, 155.39919417325888, -2.82329586839673]
  - type: unicycle_first_order_0_sphere
    start: [119.95560726613473, 102.75133533192178, -1.5735793136088065]
    goal: [91.95893797282613, 61.625333782245, 3.052514885851812]
  - type: unicycle_first_order_0_sphere
    start: [158.37412862880228, 107.38164615299313, -0.40438717250027745]
    goal: [189.92883510688347, 46.94333955995305, -2.6293207859229653]
  - type: unicycle_first_order_0_sphere
    start: [90.8533603787069, 31.537497089436517, -0.8926492417994498]
    goal: [56.6471047864895, 61.81749522974057, -0.1660881973773063]
  - type: unicycle_first_order_0_sphere
    start: [154.36515335348, 203.88476145209194, 0.9453951581326638]
    goal: [203.26742796372912, 31.25968272008001, -1.568759628237845]
  - type: unicycle_first_order_0_sphere
    start: [122.74496638974011, 133.3253613141139, -0.20152309446711625]
    goal: [14.685317119573025, 114.08260398983326, -1.8330936065284462]
  - type: unicycle_first_order_0_sphere
    start: [105.80443145539343, 163.08666375357657, -2.469296645703815]
    goal: [149.17487754912463, 229.9001331496277, 0.10645150555663285]
  - type: unicycle_first_order_0_sphere
    start: [199.80590840324152, 140.30005729907447, 0.08445242587874136]
    goal: [68.08597040615487, 143.47263857453015, 1.1054835789331836]
  - type: unicycle_first_order_0_sphere
    start: [108.57107615340153, 15.269216922540949, 1.18939859833585]
    goal: [40.20814015016675, 62.18939583668562, 3.121256956433677]
  - type: unicycle_first_order_0_sphere
    start: [186.48930837089102, 169.35380872426822, 2.430436809546781]
    goal: [152.69373093763213, 115.01861371099344, -0.6010029889526591]
  - type: unicycle_first_order_0_sphere
    start: [12.475652743487592, 98.9014836400626, 1.4478337827485648]
    goal: [165.49028632840833, 170.37618433960344, 0.2584595284690012]
  - type: unicycle_first_order_0_sphere
    start: [97.72982229556524, 80.46302239504433, 0.8477634381062762]
    goal: [65.5894857239816, 168.71902244581156, 1.039274161249966]
  - type: unicycle_first_order_0_sphere
    start: [52.31887437721765, 66.28112789962229, -1.3232193365919453]
    goal: [191.57619420898237, 114.07827314663064, 2.042542924895356]
  - type: unicycle_first_order_0_sphere
    start: [201.26138826110736, 185.1549575724147, -1.8064942929948233]
    goal: [170.8190298310659, 21.07128617590626, -0.9783829498031111]
  - type: unicycle_first_order_0_sphere
    start: [10.406454198166987, 197.9986364221879, 2.188345049512292]
    goal: [114.78914600191608, 217.67464726547104, 2.5910807404097422]
  - type: unicycle_first_order_0_sphere
    start: [76.54856308252366, 169.4911301772982, -0.3631190197824603]
    goal: [96.48035418442682, 60.55800405186616, -2.4881610582168476]
  - type: unicycle_first_order_0_sphere
    start: [161.95453837857778, 118.65037364679868, -1.784953972780139]
    goal: [47.303148464803535, 89.71641629678746, 0.4278291315055114]
  - type: unicycle_first_order_0_sphere
    start: [156.68475515445675, 68.54501693156612, -1.7001570783031343]
    goal: [193.74723094783113, 83.43367502191812, 1.3717091866465232]
  - type: unicycle_first_order_0_sphere
    start: [11.928886304122543, 146.41666716659466, 0.9699343588661486]
    goal: [209.99080259186726, 137.05661437263765, -0.8869893459426375]
  - type: unicycle_first_order_0_sphere
    start: [214.35447777865494, 151.85515816034723, 0.525942520254886]
    goal: [212.0411675758219, 123.1704678334217, 0.17399737848283037]
  - type: unicycle_first_order_0_sphere
    start: [37.57958578434177, 175.44007887237788, -1.6610293423805502]
    goal: [211.14728579410885, 209.24797985717024, 2.9368549680006826]
  - type: unicycle_first_order_0_sphere
    start: [32.771197447170735, 129.29329729542923, -2.3588865790172804]
    goal: [68.56891163360015, 134.8370632413624, 0.15928601080477556]
  - type: unicycle_first_order_0_sphere
    start: [183.64060757115158, 51.95923827967959, -0.11518933655442654]
    goal: [92.09956148111186, 72.3771056293065, -0.36403543213207223]
  - type: unicycle_first_order_0_sphere
    start: [200.47305686926668, 213.26037611706366, -0.7092743530270473]
    goal: [6.037382306761339, 133.37115883828815, -2.520701106514718]
  - type: unicycle_first_order_0_sphere
    start: [173.60839608109887, 55.21622274406936, -1.4141403906516476]
    goal: [75.83235062178596, 82.56974325774132, 1.4764030764876566]
  - type: unicycle_first_order_0_sphere
    start: [86.46974690552557, 37.2225446087145, -2.145480741370246]
    goal: [154.36460800434588, 6.578560194451395, 1.480310275694177]
  - type: unicycle_first_order_0_sphere
    start: [205.72212149798662, 56.942437908658604, 1.1158092934041717]
    goal: [202.48009611139403, 36.40627680685769, 1.788945585850759]
  - type: unicycle_first_order_0_sphere
    start: [215.3286980113077, 52.155036036175865, -2.4043340752504077]
    goal: [164.59997390369492, 127.20545918695652, 1.8106421898395704]
  - type: unicycle_first_order_0_sphere
    start: [158.47544277597905, 179.81047984936737, -3.076150654015033]
    goal: [84.32162022070032, 50.4951186773912, 1.1545952666520005]
  - type: unicycle_first_order_0_sphere
    start: [208.20187940773897, 164.16494724710887, -1.7925149724465461]
    goal: [227.23684674998324, 140.98699125113828, 3.122514509900377]
  - type: unicycle_first_order_0_sphere
    start: [11.86877222593193, 111.68435876836993, -2.141733001902936]
    goal: [102.12061496938989, 87.86698152254503, -0.903676522689528]
  - type: unicycle_first_order_0_sphere
    start: [59.98753206234063, 17.443041955341172, -2.584712091296706]
    goal: [222.26364423228043, 167.71271124928242, -1.930926155631842]
  - type: unicycle_first_order_0_sphere
    start: [162.57646960655848, 89.08873387735406, -2.2565146171398967]
    goal: [96.3055216095744, 108.62167186168968, -0.41323213733841646]
  - type: unicycle_first_order_0_sphere
    start: [186.02606668433486, 35.881162704834466, 0.8912644518587935]
    goal: [1.2314289682745345, 198.72745492206732, 3.1369026469305625]
  - type: unicycle_first_order_0_sphere
    start: [1.5470660396762324, 24.191045482931198, 2.5162357904226687]
    goal: [184.68606567031904, 167.01344293659253, -1.1561460749883523]
  - type: unicycle_first_order_0_sphere
    start: [74.21293939518529, 71.4456206613959, 0.2704022901544869]
    goal: [157.29976571819313, 148.21747471426883, -0.9291307149290771]
  - type: unicycle_first_order_0_sphere
    start: [178.30673886973167, 5.020472213220508, -0.5264303054490149]
    goal: [92.08424933374481, 81.86930390963565, 1.33565436397632]
  - type: unicycle_first_order_0_sphere
    start: [41.613246078501724, 15.436206289639616, 2.5950895341334697]
    goal: [7.273099229711925, 212.35603106598955, 0.5668337371647638]
  - type: unicycle_first_order_0_sphere
    start: [79.69500869472583, 195.5322416450803, 2.9953730469652173]
    goal: [99.41911003233895, 74.87794420975682, -1.799680490871039]
  - type: unicycle_first_order_0_sphere
    start: [79.86127515817199, 173.28351563567156, 0.9056573397628709]
    goal: [220.81132494842984, 88.01650525683557, -0.14017608095583656]
  - type: unicycle_first_order_0_sphere
    start: [219.39283925619117, 185.69282267981296, 1.0716476100610537]
    goal: [155.65520267561652, 117.52345809162296, 1.8121524732630876]
  - type: unicycle_first_order_0_sphere
    start: [180.21799691726525, 176.94507480137963, 2.00208522963234]
    goal: [130.06144176109953, 157.22465782813669, -0.9010600737889218]
  - type: unicycle_first_order_0_sphere
    start: [136.3861563583685, 6.282036445370864, 0.7493141008440625]
    goal: [148.7537390242074, 196.4659825634313, -2.0585748987085526]
  - type: unicycle_first_order_0_sphere
    start: [116.85738487755174, 228.59118462571584, 0.3654511215410845]
    goal: [194.12950391668286, 138.77702255920613, 2.7000692602039225]
  - type: unicycle_first_order_0_sphere
    start: [5.167903726566524, 57.62992456493754, -2.4284341075351192]
    goal: [175.01329306308375, 100.08440888353016, 1.6092232571814415]
  - type: unicycle_first_order_0_sphere
    start: [8.618164857800343, 110.5810255123792, 0.770420251835847]
    goal: [212.87699267725577, 196.51543909085592, -2.6454486000750492]
  - type: unicycle_first_order_0_sphere
    start: [219.71390174452247, 188.50013591965083, 1.6759218764171804]
    goal: [45.056614010604164, 113.08867817943457, -1.7149881731235483]
  - type: unicycle_first_order_0_sphere
    start: [150.1417340490231, 117.73637699565433, -1.756844893735739]
    goal: [198.79836436997616, 98.12139489583177, -1.9833873554786743]
  - type: unicycle_first_order_0_sphere
    start: [63.01134162229839, 208.1473500091632, -3.062008501275613]
    goal: [94.54552959303719, 173.53940887945075, 1.4468079954429083]
  - type: unicycle_first_order_0_sphere
    start: [1.0514671220921201, 170.75843592338978, 2.023692591374802]
    goal: [112.40903360761263, 110.66135200286827, 1.8371457047867397]
  - type: unicycle_first_order_0_sphere
    start: [167.2993668498823, 102.90746584877755, 1.1795922879272496]
    goal: [105.21915022635396, 133.64997320994465, -2.859467587798914]
  - type: unicycle_first_order_0_sphere
    start: [175.58667394365239, 89.98410549049059, -0.0567399169634446]
    goal: [49.05547093531111, 212.0936465220386, -2.8161768760051746]
  - type: unicycle_first_order_0_sphere
    start: [57.301718029648455, 47.79038828462659, 0.3017088503161043]
    goal: [32.41509824406568, 188.38502873715706, 2.129822540352884]
  - type: unicycle_first_order_0_sphere
    start: [91.80187054638363, 22.852005464907986, -1.0796426014186702]
    goal: [51.56138348578013, 110.00903997184761, -1.1143117121759403]
  - type: unicycle_first_order_0_sphere
    start: [171.40817194687367, 153.37535845709473, -1.5007284032030794]
    goal: [142.38028740821474, 33.78111641284313, -1.8453906392174304]
  - type: unicycle_first_order_0_sphere
    start: [55.30838793798092, 74.21343682821703, -1.308631716276496]
    goal: [223.07821583765443, 177.887297330286, -1.8530139505971581]
  - type: unicycle_first_order_0_sphere
    start: [122.91286600862134, 174.83611390496003, -1.4225881547103596]
    goal: [107.64002439168601, 44.72441098805868, 0.2954964793861148]
  - type: unicycle_first_order_0_sphere
    start: [230.4784250945508, 30.473406306653132, -0.6124048793991079]
    goal: [6.933826709349885, 225.2267299042895, 1.4293196313169139]
  - type: unicycle_first_order_0_sphere
    start: [119.04331153851518, 54.22002693387835, 3.1156145241888185]
    goal: [92.27487460684118, 32.13712586168459, 1.1256967472556836]
  - type: unicycle_first_order_0_sphere
    start: [127.20988438434229, 34.43031588335913, 3.0209997836359097]
    goal: [204.66613319527062, 197.7213339693753, 1.3459688983349798]
  - type: unicycle_first_order_0_sphere
    start: [167.0949492485195, 215.37130139523498, -0.9297454908384926]
    goal: [172.24232727964548, 15.686999991883154, 3.0169880076927287]
  - type: unicycle_first_order_0_sphere
    start: [229.63872299806104, 129.09546743171134, 2.394206423158379]
    goal: [216.11404408601166, 15.333409482813124, 2.884382534250995]
  - type: unicycle_first_order_0_sphere
    start: [101.84675566580502, 119.3737158327823, 3.0592972694980105]
    goal: [57.751097865727566, 106.5164938787637, -1.344340998272553]
  - type: unicycle_first_order_0_sphere
    start: [175.3263975171424, 149.09593451422552, -2.6368882822278525]
    goal: [34.91390753492884, 70.1536742561065, -0.09777546254276936]
  - type: unicycle_first_order_0_sphere
    start: [72.33269995337288, 134.42188692031337, 1.4523735208267619]
    goal: [97.92846804220667, 213.53221595207276, 2.698166109977442]
  - type: unicycle_first_order_0_sphere
    start: [28.36031389041448, 126.67206808395001, -1.9889233279581333]
    goal: [172.04708971618987, 33.50113485329582, 0.31696577945122595]
  - type: unicycle_first_order_0_sphere
    start: [45.599510355857916, 97.94282656178277, -2.7735410788220465]
    goal: [93.71415842168965, 34.320384879212064, -1.19637397183845]
  - type: unicycle_first_order_0_sphere
    start: [28.762602754611667, 175.8209873188681, -2.9054269779622706]
    goal: [82.98347226036303, 21.460775243974496, -0.010767299486359239]
  - type: unicycle_first_order_0_sphere
    start: [124.60605949197573, 217.7383999050799, -2.8834093884246177]
    goal: [196.03169625447, 95.00603786364053, 2.137166991669047]
  - type: unicycle_first_order_0_sphere
    start: [125.17719603162868, 14.52111149734941, -2.048983939675624]
    goal: [179.01374079495923, 162.1223124972069, 0.028613598526600725]
  - type: unicycle_first_order_0_sphere
    start: [4.2705890509435696, 35.17421503275842, 0.40996593714226925]
    goal: [133.3478788032841, 98.50091839541636, 2.849248320740073]
  - type: unicycle_first_order_0_sphere
    start: [100.90216286693519, 120.62430174119277, -0.32406400524516155]
    goal: [189.15739434052952, 70.91141530481752, 1.678097404591818]
  - type: unicycle_first_order_0_sphere
    start: [183.2419573086778, 164.39940484572583, 1.3574051949437962]
    goal: [107.65632684273596, 179.21304301355337, 0.02454230044725003]
  - type: unicycle_first_order_0_sphere
    start: [32.24394179525324, 84.05311554191684, 0.20364306660072762]
    goal: [5.753759283504691, 11.711195293761685, 1.912517208793635]
  - type: unicycle_first_order_0_sphere
    start: [43.15964722062692, 92.87690313074728, -1.5794798518035345]
    goal: [160.83329053326534, 107.20603409248966, -1.2300758180952174]
  - type: unicycle_first_order_0_sphere
    start: [47.070814397683975, 30.388499723653275, -0.13723790754615894]
    goal: [93.5728970216184, 73.52823641363044, -2.5202700280892345]
  - type: unicycle_first_order_0_sphere
    start: [155.8281572944812, 4.213447274698663, -0.001273115192883978]
    goal: [191.80856629266552, 20.03286936679944, -0.6119622762709929]
  - type: unicycle_first_order_0_sphere
    start: [95.89783718127931, 1.1949819073935222, 1.6286984183384616]
    goal: [30.854985060715382, 53.766637127457585, 1.7082590436328502]
  - type: unicycle_first_order_0_sphere
    start: [215.30058602873478, 94.58142943102827, -0.7572938380491561]
    goal: [158.92836201624627, 157.95315002231374, -2.9657482473683845]
  - type: unicycle_first_order_0_sphere
    start: [5.916806961189598, 3.898472085214069, 2.668965684526892]
    goal: [231.17995609387347, 37.0480379235014, 0.6286058623724387]
  - type: unicycle_first_order_0_sphere
    start: [145.99616021775705, 39.590449074162485, 2.6498696772105648]
    goal: [172.18671407430887, 9.50785122366738, 1.1215478500535907]
  - type: unicycle_first_order_0_sphere
    start: [187.62562776371593, 36.31010939019799, 1.003938966918593]
    goal: [153.7950168761253, 159.9376767824338, -0.050215148988260516]
  - type: unicycle_first_order_0_sphere
    start: [196.86418606555446, 227.86584703482058, 0.5224675029256898]
    goal: [65.89276826684377, 122.15685707078336, -0.10814503269220976]
  - type: unicycle_first_order_0_sphere
    start: [230.49695962989753, 68.38273715439878, -1.501133177735979]
    goal: [12.408617090148473, 112.95155077116719, 2.6273306831784016]
  - type: unicycle_first_order_0_sphere
    start: [186.82636132982668, 53.83991120018074, 1.2992279837108969]
    goal: [42.79106045987584, 185.66822439822866, -2.3653117054161723]
  - type: unicycle_first_order_0_sphere
    start: [21.601489115476507, 184.14974367296077, -2.008898648394721]
    goal: [44.785035514918306, 210.7601598625398, -1.4124088967896258]
  - type: unicycle_first_order_0_sphere
    start: [21.454856873039347, 131.03458107449367, 0.9868767380683678]
    goal: [179.39605006662356, 128.98034006169001, 2.3084523565063924]
  - type: unicycle_first_order_0_sphere
    start: [171.9826382375847, 35.47453235027369, 2.498454709858292]
    goal: [105.24147652694899, 21.35199149746106, 2.9463711243411588]
  - type: unicycle_first_order_0_sphere
    start: [135.66575130921197, 77.3665837306806, 2.9537160737847206]
    goal: [211.28011820354652, 143.88027777626888, 1.7972743355568825]
  - type: unicycle_first_order_0_sphere
    start: [48.68938543533653, 74.38552332983738, 0.9943787596885327]
    goal: [2.789621085254585, 104.15987588493047, -1.6070695850927337]
  - type: unicycle_first_order_0_sphere
    start: [125.52360562894411, 210.61584301301258, -0.7393486757772187]
    goal: [12.872613870227411, 101.35968312054726, -2.1964752531814624]
  - type: unicycle_first_order_0_sphere
    start: [117.61003117600012, 221.98394103394403, -2.9232495738007658]
    goal: [146.62659402281375, 7.946108178342012, 0.4984330792269205]
  - type: unicycle_first_order_0_sphere
    start: [96.48742191012185, 178.1142477906897, -0.13757758645326623]
    goal: [217.7872805944469, 129.80252560968515, -1.701222468136516]
  - type: unicycle_first_order_0_sphere
    start: [170.80108439097685, 94.1554071490093, 3.1414757722833135]
    goal: [137.9270134835091, 167.66577933832932, -1.6893281746015558]
  - type: unicycle_first_order_0_sphere
    start: [146.82537308037877, 104.38391418539965, -0.5127179373911148]
    goal: [49.326702404917796, 122.35212041491944, -0.1053455192900743]
  - type: unicycle_first_order_0_sphere
    start: [180.10206684256647, 110.35816122097228, 1.4172800627834725]
    goal: [90.2155834416523, 14.76504031550445, -0.33802268081488407]
  - type: unicycle_first_order_0_sphere
    start: [99.00183790997323, 40.34780364609207, -2.889981392087461]
    goal: [36.29315022635291, 2.4466177937983473, -2.499274999134054]
  - type: unicycle_first_order_0_sphere
    start: [213.05840791680802, 134.8100842182088, 0.6056707046994729]
    goal: [2.934405282731069, 208.73516936519462, 1.5421815579148834]
  - type: unicycle_first_order_0_sphere
    start: [215.08847791740138, 195.433325069627, 0.42269170130259726]
    goal: [212.46285605783092, 124.1377090586928, -0.6636111707768486]
  - type: unicycle_first_order_0_sphere
    start: [165.7470509185671, 40.780809860811225, -0.2712585489331758]
    goal: [65.14069614385278, 97.2117875355695, 2.4823430221518716]
  - type: unicycle_first_order_0_sphere
    start: [103.73505391731403, 130.56190208999416, 1.7416400586116243]
    goal: [72.13479286696501, 97.00133773718866, 1.6002329045770676]
  - type: unicycle_first_order_0_sphere
    start: [171.41315890447308, 61.979054607730724, -0.7926179518435825]
    goal: [68.13772480649901, 3.9257496138075783, 0.648729209120301]
  - type: unicycle_first_order_0_sphere
    start: [218.46990460088145, 77.65923318451348, -1.3143550346795552]
    goal: [51.581422919841145, 228.65510060445362, 1.3168714545385996]
  - type: unicycle_first_order_0_sphere
    start: [75.93026120106248, 197.0475354348323, 1.8775135253846775]
    goal: [109.94057632961292, 129.34280676997165, 2.467190891968973]
  - type: unicycle_first_order_0_sphere
    start: [153.12286782432417, 21.751749386539352, -0.09271472553174931]
    goal: [1.3460699933994822, 54.13564163897291, -0.3056342449271843]
  - type: unicycle_first_order_0_sphere
    start: [209.2039638820865, 73.90985662371689, -0.3975701103115914]
    goal: [102.59499643499488, 31.911780341680938, -0.1638139762826949]
  - type: unicycle_first_order_0_sphere
    start: [49.644571182190255, 96.99281317330002, 0.11617558061178945]
    goal: [227.8422848741174, 93.61021865656842, 0.5449082302776969]
  - type: unicycle_first_order_0_sphere
    start: [50.32046284645535, 156.08884146620156, -2.2953881862835512]
    goal: [62.631563670978316, 130.43441481466198, 0.14714748831805258]
  - type: unicycle_first_order_0_sphere
    start: [191.59891371321552, 113.26762790826875, -2.039069321332679]
    goal: [10.573853680283758, 150.36586737949588, -2.5770672329345654]
  - type: unicycle_first_order_0_sphere
    start: [105.23874938203437, 9.169721544050027, -1.2801674255066084]
    goal: [4.884925100119304, 177.78933446740766, -0.7901774280747564]
  - type: unicycle_first_order_0_sphere
    start: [219.604625570129, 13.701311845520266, -3.09240399969459]
    goal: [43.20410780959298, 188.7488190859137, -3.043783067713318]
  - type: unicycle_first_order_0_sphere
    start: [131.66002205679703, 9.804611976927735, -1.9733852403068801]
    goal: [119.18059846483565, 129.12332566897808, -1.7420017039190423]
  - type: unicycle_first_order_0_sphere
    start: [74.94647070552612, 26.147720393372378, -2.1869954358479347]
    goal: [93.80813120748257, 100.18234391329116, -0.0201283947499431]
  - type: unicycle_first_order_0_sphere
    start: [100.25676955990282, 39.93304891941837, -0.14067218841279905]
    goal: [201.6153800760697, 219.03305513809738, 2.2178855744084]
  - type: unicycle_first_order_0_sphere
    start: [46.79322711424562, 16.785024962787755, 0.2664047511784755]
    goal: [185.70310234864345, 209.20832451310068, -2.4327770179118993]
  - type: unicycle_first_order_0_sphere
    start: [191.65820054089062, 190.25597444468002, -2.7614312809933894]
    goal: [57.64467295938988, 122.52555249579719, 0.9351636584350453]
  - type: unicycle_first_order_0_sphere
    start: [113.61019856504625, 1.6680026142253692, -0.2469598504705992]
    goal: [112.12670192916366, 231.37712622758113, 2.1169942250128573]
  - type: unicycle_first_order_0_sphere
    start: [126.68820670744924, 123.36734499256127, -1.289857949400082]
    goal: [24.754597169286228, 219.42773055289967, 1.5706248128597808]
  - type: unicycle_first_order_0_sphere
    start: [213.90292472284867, 68.38916221573193, -0.2743558370211536]
    goal: [31.27485962106585, 28.61448811295037, -0.045037475402648575]
  - type: unicycle_first_order_0_sphere
    start: [99.3583032103447, 138.84814168503843, 0.3022947100419464]
    goal: [154.10223502704656, 21.862201429015645, 0.0008559812536055311]
  - type: unicycle_first_order_0_sphere
    start: [150.90774041983278, 75.71409252484357, -0.5055799714249307]
    goal: [99.34497474543227, 179.44527109141538, 2.9305697945036933]
  - type: unicycle_first_order_0_sphere
    start: [189.43581720754224, 114.4414662621823, -0.006294377532030104]
    goal: [106.13242493597325, 106.71909925199687, 2.3264576823436967]
  - type: unicycle_first_order_0_sphere
    start: [103.12212325770571, 152.6285187104974, -1.9865016499840353]
    goal: [133.24299899930884, 79.87896310600757, 0.6440410485176042]
  - type: unicycle_first_order_0_sphere
    start: [223.2617961504213, 35.02987504865708, 1.0132621090033709]
    goal: [174.6633850619658, 166.96631817987588, -1.2587589067033798]
  - type: unicycle_first_order_0_sphere
    start: [228.53652334339483, 173.83463417168147, 0.724990964513164]
    goal: [213.11753937324877, 74.52605377902961, -1.6666536454469054]
  - type: unicycle_first_order_0_sphere
    start: [109.53474719011781, 52.094337856475725, 1.6768657755501861]
    goal: [84.43018452593004, 13.645532280398642, -2.744778296509537]
  - type: unicycle_first_order_0_sphere
    start: [60.71815291470919, 16.07239650801117, -0.9634946051835502]
    goal: [114.89763190053112, 81.61912059118565, -0.2947718321299493]
  - type: unicycle_first_order_0_sphere
    start: [59.31990815839506, 221.0512579507976, 2.770526254257666]
    goal: [40.07948558250642, 206.9415130762071, -0.926980134299543]
  - type: unicycle_first_order_0_sphere
    start: [76.35284349947143, 73.29149101699417, 1.7623761239045104]
    goal: [19.297989155112642, 112.45726920355351, 1.6431046042545523]
  - type: unicycle_first_order_0_sphere
    start: [53.95076155631924, 126.60975967379474, -2.219532830677869]
    goal: [232.9851263423904, 140.6021635194438, -0.9964628095903221]
  - type: unicycle_first_order_0_sphere
    start: [220.63034201055657, 163.84262817513806, -2.021483889871311]
    goal: [210.35726450557715, 40.15110284335348, 2.849718799562072]
  - type: unicycle_first_order_0_sphere
    start: [180.99891262963536, 40.0346464456629, -1.0568039197816406]
    goal: [232.71902686214213, 170.95375864752236, 1.1170641561745418]
  - type: unicycle_first_order_0_sphere
    start: [109.23738289168233, 117.73023573638314, 0.5781942031617091]
    goal: [20.426039128453453, 128.81427183546583, -0.09989285883052279]
  - type: unicycle_first_order_0_sphere
    start: [117.12769492129169, 127.42116761069765, 1.349062520500051]
    goal: [139.61751535421803, 177.89480366998663, -0.3802055032045266]
  - type: unicycle_first_order_0_sphere
    start: [80.20923958402156, 220.65842893659698, -0.7218045477198096]
    goal: [91.69237677014569, 106.24382292269486, -0.055540795939466925]
  - type: unicycle_first_order_0_sphere
    start: [141.2726960993836, 75.47314452668977, 0.8411028607835433]
    goal: [118.91403605316397, 85.07146647049753, -2.927549117500078]
  - type: unicycle_first_order_0_sphere
    start: [68.98689479424456, 189.65581426227175, 2.062879999663786]
    goal: [178.011355478121, 27.520100850319015, -1.5026093433895853]
  - type: unicycle_first_order_0_sphere
    start: [131.8041209425774, 65.77689646484538, 2.9298153907820463]
    goal: [88.91937317539941, 85.63202035000937, -1.6232173972543684]
  - type: unicycle_first_order_0_sphere
    start: [204.493594288194, 89.02695770448395, -0.5738702407365666]
    goal: [133.17068569087843, 199.94173373988352, 0.8121689019890845]
  - type: unicycle_first_order_0_sphere
    start: [176.49573481912967, 76.92131594660658, -1.947648291521658]
    goal: [97.28621218938015, 232.5266937889526, 3.07206245556437]
  - type: unicycle_first_order_0_sphere
    start: [218.33070492786362, 33.81002143401664, -3.1203444852783826]
    goal: [118.92031890182722, 208.39711030735077, -1.6575944616546783]
  - type: unicycle_first_order_0_sphere
    start: [54.54864052091202, 34.41285454691297, -2.028312229518477]
    goal: [26.50638619602125, 64.40169403906579, 2.173044460593565]
  - type: unicycle_first_order_0_sphere
    start: [36.895608253787216, 125.91033684193782, 1.851107968841478]
    goal: [204.03460584520656, 6.136668298009612, -2.557497193302947]
  - type: unicycle_first_order_0_sphere
    start: [39.42649891128952, 160.10103773172224, 2.5330904931542406]
    goal: [121.09774433495325, 217.83227362870355, 3.0010200823936417]
  - type: unicycle_first_order_0_sphere
    start: [128.95895938560204, 199.3987432812905, 1.9258055730664312]
    goal: [14.849965668765352, 109.88822182097184, -1.566714319027389]
  - type: unicycle_first_order_0_sphere
    start: [71.44804300044618, 147.23985864562118, -0.08165839582395495]
    goal: [22.10354225273087, 31.318364490066074, -1.6618341365624811]
  - type: unicycle_first_order_0_sphere
    start: [224.68849357337032, 183.68700948958815, -2.40207268403904]
    goal: [45.683837316619815, 98.09606223699033, -0.18510916207737438]
  - type: unicycle_first_order_0_sphere
    start: [231.47116785887735, 167.167688544716, 2.8578922728858345]
    goal: [170.91323544639093, 59.2955163708779, 1.3247648175022366]
  - type: unicycle_first_order_0_sphere
    start: [187.77850468143995, 223.98662169163325, -0.17578093256035165]
    goal: [190.03355346203128, 226.19670077428552, -0.6141483892262776]
  - type: unicycle_first_order_0_sphere
    start: [166.95458772151767, 157.3585522995672, 2.460818651001828]
    goal: [220.71874387014537, 80.24982530905282, -1.9843526289154683]
  - type: unicycle_first_order_0_sphere
    start: [77.11399624614235, 182.36783667550435, -1.1580397150892476]
    goal: [7.997603528827949, 165.7084566876903, 0.010325836551408507]
  - type: unicycle_first_order_0_sphere
    start: [15.82075510732789, 154.5504998702008, -1.3456651125476535]
    goal: [162.52642484846513, 25.12768167179676, -0.521390793875355]
  - type: unicycle_first_order_0_sphere
    start: [103.25422306122888, 1.175978075425047, -0.23426108935358192]
    goal: [56.81255991324575, 4.537513308608217, 0.21099410470350044]
  - type: unicycle_first_order_0_sphere
    start: [84.1637564143328, 4.605196476343702, 2.6437383900517295]
    goal: [110.19468280133319, 175.81391132709913, -0.4201759046578304]
  - type: unicycle_first_order_0_sphere
    start: [180.52539850037147, 229.31836933321972, -1.0108386976183064]
    goal: [17.8790431747182, 52.710053137952585, -1.669964083723096]
  - type: unicycle_first_order_0_sphere
    start: [42.87093116381252, 72.28753949094059, -1.9464531378511596]
    goal: [153.566912445324, 42.47981105981681, -0.06270514643165237]
  - type: unicycle_first_order_0_sphere
    start: [195.1395553127117, 79.39382622858014, -1.3207545467230537]
    goal: [116.07200697373959, 32.05753206371544, 1.1638973109306443]
  - type: unicycle_first_order_0_sphere
    start: [84.86539215256252, 111.4330652232274, 0.6707025497999304]
    goal: [148.7126992632916, 203.2596733870182, 0.19613248333697175]
  - type: unicycle_first_order_0_sphere
    start: [166.39873462250995, 78.17270298636498, -2.309427214411326]
    goal: [6.842102528842958, 187.0785645951434, -1.0492140738894502]
  - type: unicycle_first_order_0_sphere
    start: [101.12630106444585, 34.92759668029013, -1.0790467103102874]
    goal: [107.5819914716285, 99.74491166853984, -0.6417046524109087]
  - type: unicycle_first_order_0_sphere
    start: [92.11262105185874, 62.24181381593153, 1.3177700573049966]
    goal: [221.04234272654682, 66.10823126759779, 2.9908015397820584]
  - type: unicycle_first_order_0_sphere
    start: [77.416918904193, 194.54485177585934, -2.8172341501271463]
    goal: [3.304389116587155, 42.65198603767156, -2.505731924870989]
  - type: unicycle_first_order_0_sphere
    start: [197.5359886500454, 4.073682631339724, 1.102221011474887]
    goal: [231.71312496551604, 110.43863983174137, 2.905724798562815]
  - type: unicycle_first_order_0_sphere
    start: [55.322610624879836, 98.55148275174561, -2.7092910706892406]
    goal: [24.32832776255622, 25.589347052987485, 2.156452892818833]
  - type: unicycle_first_order_0_sphere
    start: [97.07641149873618, 127.28009788722309, -0.9491504227030818]
    goal: [193.30295722932317, 139.42065167717544, -0.3903619055527874]
  - type: unicycle_first_order_0_sphere
    start: [232.62071684402667, 232.51967725901355, 2.6909889302816383]
    goal: [209.0587796648614, 205.65871761103853, 0.6809848611675622]
  - type: unicycle_first_order_0_sphere
    start: [213.51093355464084, 121.29703886157117, 1.264774977563503]
    goal: [195.38395439585994, 62.61785496412574, 0.4993789684225769]
  - type: unicycle_first_order_0_sphere
    start: [78.13966950109514, 92.58115200353167, -0.8998656589476175]
    goal: [40.21380876440715, 36.261498904639375, -2.1040416369073647]
  - type: unicycle_first_order_0_sphere
    start: [65.1506392088606, 170.7880958971784, 2.8297656889634446]
    goal: [39.149657904032296, 19.721280831574354, 2.581167920401926]
  - type: unicycle_first_order_0_sphere
    start: [165.0908772908166, 159.43701276625114, -1.1990044219867368]
    goal: [151.10023864255444, 173.0564286714093, -1.3555174350058052]
  - type: unicycle_first_order_0_sphere
    start: [112.64715592370794, 39.40241462760102, 0.914514194842388]
    goal: [100.80418413225878, 12.23054153081501, 0.01375086925280744]
  - type: unicycle_first_order_0_sphere
    start: [142.33437190606267, 176.09840106084275, -0.318999167032302]
    goal: [89.06362854886201, 207.08968027497943, -0.3199578860856529]
  - type: unicycle_first_order_0_sphere
    start: [79.25832551840512, 139.150043778556, 2.806153613332059]
    goal: [45.22420262856766, 93.64642125519495, -2.5345435180431775]
  - type: unicycle_first_order_0_sphere
    start: [226.39158680423986, 68.00670529934249, -0.5915947765291678]
    goal: [66.44972284001216, 152.65282160301132, -0.916504442487621]
  - type: unicycle_first_order_0_sphere
    start: [158.38380653481158, 105.93817910110165, 1.0249653257240015]
    goal: [223.26997523692702, 105.37145891821862, 2.510393472704224]
  - type: unicycle_first_order_0_sphere
    start: [122.15802531906179, 194.9450965415858, -1.2902453905763396]
    goal: [68.09821481193976, 184.75919106338102, -2.3429134883270217]
  - type: unicycle_first_order_0_sphere
    start: [85.58978266246072, 83.42435285100174, 2.5806148134459432]
    goal: [230.97093239860058, 12.891007187756294, -0.371310971707266]
  - type: unicycle_first_order_0_sphere
    start: [80.00480959678193, 167.02867193652375, 0.7864388585612141]
    goal: [54.33490441254829, 179.22208788748708, -1.320664976084402]
  - type: unicycle_first_order_0_sphere
    start: [208.94283944164908, 61.079521042322874, 0.8577391307759239]
    goal: [52.10589221898699, 104.926151192548, 2.2574826515496227]
  - type: unicycle_first_order_0_sphere
    start: [100.6524762656015, 75.54005808877137, 2.238083148943021]
    goal: [52.17984099580351, 184.9110768315456, 0.6873670164492354]
  - type: unicycle_first_order_0_sphere
    start: [40.27395366578159, 68.21287176813476, 0.1649118934314644]
    goal: [155.63918577821053, 225.8973780372979, 2.812948888945905]
  - type: unicycle_first_order_0_sphere
    start: [147.4511059564873, 183.17344771440213, -0.13885013570761995]
    goal: [100.37060399811861, 66.26605573826328, -2.5084035228738517]
  - type: unicycle_first_order_0_sphere
    start: [48.306007675709246, 157.68618795872382, 0.2797530884613262]
    goal: [18.16901382562481, 165.73804599498285, -1.0210724028942306]
  - type: unicycle_first_order_0_sphere
    start: [141.96156979640182, 161.28975227389697, -0.35031923887569105]
    goal: [213.20073172814213, 13.715601453507887, -1.387299785634439]
  - type: unicycle_first_order_0_sphere
    start: [108.89726102498878, 111.31077895990329, 0.8904723749501997]
    goal: [62.804622233756135, 46.82064802127448, 0.9400002991791636]
  - type: unicycle_first_order_0_sphere
    start: [49.338689743306716, 81.07212235015183, 2.770859564869628]
    goal: [59.23004908436287, 31.489462463725232, -0.3104579354256982]
  - type: unicycle_first_order_0_sphere
    start: [79.4452108531429, 121.5512134227404, 2.189522067024166]
    goal: [144.43380432308092, 224.02589447139695, -2.110337376207417]
  - type: unicycle_first_order_0_sphere
    start: [77.72786109960812, 183.87509210993943, -2.8270293320915165]
    goal: [22.18337167750351, 211.82268766243723, -1.0856196332874881]
  - type: unicycle_first_order_0_sphere
    start: [228.61312180116252, 204.6094023730622, 2.610780668234799]
    goal: [40.3470351287696, 75.04212445250768, -2.21722992144572]
  - type: unicycle_first_order_0_sphere
    start: [65.15808064736468, 230.50382979069977, -0.18575826368242332]
    goal: [184.9913059679994, 82.76399164799889, -0.7427224138121051]
  - type: unicycle_first_order_0_sphere
    start: [197.2751882056796, 230.16534939747817, -2.989936551161236]
    goal: [164.89493074028408, 90.14432500112585, 2.0736752242620966]
  - type: unicycle_first_order_0_sphere
    start: [95.73978742782847, 103.59171862772465, 1.9540520558841505]
    goal: [179.55357334414745, 1.775524681711957, 1.029294849823449]
  - type: unicycle_first_order_0_sphere
    start: [159.93540459791728, 116.64365103974566, 0.40238012112817634]
    goal: [98.30325951296271, 16.604272261385006, 1.2872876103386472]
  - type: unicycle_first_order_0_sphere
    start: [2.7957824687478166, 16.625229282417525, -1.9517546944826332]
    goal: [207.63323323535255, 218.3627433626458, 1.0928942117858602]
  - type: unicycle_first_order_0_sphere
    start: [197.9110456642576, 62.02662290951937, -0.329932463391188]
    goal: [136.52287428189112, 104.98980406910363, 1.8049814659680044]
  - type: unicycle_first_order_0_sphere
    start: [117.22403597251252, 162.145950935575, -0.8233931904917888]
    goal: [123.94734964614264, 189.02200398988361, -2.3984764069706883]
  - type: unicycle_first_order_0_sphere
    start: [71.40968886349471, 204.72753496476807, 1.9221786808004158]
    goal: [153.98453909433965, 202.95074169295788, 1.4119807257482773]
  - type: unicycle_first_order_0_sphere
    start: [192.42093630371718, 198.57304792259714, 1.6348942325839149]
    goal: [83.26482423574711, 224.0564857804515, 2.6894282044914677]
  - type: unicycle_first_order_0_sphere
    start: [88.19211923493688, 153.92688824396146, -2.469934788262293]
    goal: [221.88687349529496, 33.40743638246356, 3.072562208504235]
  - type: unicycle_first_order_0_sphere
    start: [227.62056327573075, 47.670989589951674, -1.1955938422700874]
    goal: [191.85576193389235, 177.61624146580402, 0.41065864945516095]
  - type: unicycle_first_order_0_sphere
    start: [7.250760357827787, 140.89346855528436, -2.1654130157764286]
    goal: [203.63768768529104, 157.36482040039223, -1.7217671833844481]
  - type: unicycle_first_order_0_sphere
    start: [188.78447028421883, 85.85357959946909, -0.7835383766642088]
    goal: [77.90200123063751, 80.71769462127358, 2.5747340356201445]
  - type: unicycle_first_order_0_sphere
    start: [175.59590530406004, 29.82661975015005, 1.3980506807798179]
    goal: [24.930629542386054, 159.34321799561724, 1.5408773248841285]
  - type: unicycle_first_order_0_sphere
    start: [144.01550480178636, 204.04251039141866, -2.012136556644978]
    goal: [52.65744202833961, 199.86943303669938, 2.8018151468333663]
  - type: unicycle_first_order_0_sphere
    start: [19.57425891311272, 67.98151948874538, -1.582590165056763]
    goal: [121.22820055482845, 225.65817857468036, 1.3617027173970184]
  - type: unicycle_first_order_0_sphere
    start: [168.43519011216333, 20.930131701316924, -0.016466664690318655]
    goal: [131.24200451910542, 152.59007635219854, 2.4532558517943306]
  - type: unicycle_first_order_0_sphere
    start: [79.13737805720777, 68.80596667192027, 0.8938547145128082]
    goal: [139.83165672507238, 8.608920258344847, 0.2719549297604953]
  - type: unicycle_first_order_0_sphere
    start: [89.91710050203078, 83.02905244530736, 0.9820760239167603]
    goal: [161.38025684381515, 86.45716968065189, -0.2214102234131996]
  - type: unicycle_first_order_0_sphere
    start: [63.47147721149772, 146.99138918337795, 2.5476773626446647]
    goal: [27.22839012097516, 148.0149385115844, 3.0020715566278477]
  - type: unicycle_first_order_0_sphere
    start: [182.82824560989533, 86.99537443821771, -2.3958414266409322]
    goal: [63.10241845753722, 22.587889781246677, 1.4742815616052134]
  - type: unicycle_first_order_0_sphere
    start: [77.87368802394919, 46.91017888356511, 0.1168441295037912]
    goal: [181.97368217854486, 15.721478519061609, -2.3708255848924917]
  - type: unicycle_first_order_0_sphere
    start: [39.2976179149254, 55.85679253779971, -2.1552965604470744]
    goal: [40.27856257118875, 184.27969391552395, 1.1146053773944287]
  - type: unicycle_first_order_0_sphere
    start: [187.2287646754212, 99.59675916326566, 1.8477308885550805]
    goal: [54.40915804452699, 150.80039372626766, -2.227937375279893]
  - type: unicycle_first_order_0_sphere
    start: [34.782503960483446, 57.285403846359415, 2.0482586464932595]
    goal: [112.28404029543621, 65.10819646248181, 0.643742200755014]
  - type: unicycle_first_order_0_sphere
    start: [145.80826589331784, 2.8808291995627826, -0.7947710123081801]
    goal: [15.93915145498948, 171.06870357975873, -2.7907492599900734]
  - type: unicycle_first_order_0_sphere
    start: [211.3087390793089, 118.55571051658067, 3.0055048417428125]
    goal: [69.1700317383547, 34.892011324775204, 1.4162911534334794]
  - type: unicycle_first_order_0_sphere
    start: [28.508608635638275, 30.84366142748438, 2.841448623140651]
    goal: [190.8425642205267, 64.64256854515972, 2.788730343494458]
  - type: unicycle_first_order_0_sphere
    start: [162.00507309961745, 197.60258529914756, 2.5753672556828064]
    goal: [168.84012517637382, 158.27062640064318, 0.6448030708021353]
  - type: unicycle_first_order_0_sphere
    start: [218.7489229385676, 196.48401630571567, 2.0245825224447005]
    goal: [185.08258509346783, 132.99651450189833, 2.319908902730636]
  - type: unicycle_first_order_0_sphere
    start: [157.03780815529333, 122.29616795512615, -0.8995205219207785]
    goal: [108.8275859385983, 188.56828965820748, 0.41675365922478047]
  - type: unicycle_first_order_0_sphere
    start: [186.70113224873498, 33.799920507906506, -1.6596660716339309]
    goal: [148.0519189987714, 86.47779708344298, -0.20798111447234158]
  - type: unicycle_first_order_0_sphere
    start: [84.08097999414723, 135.1078136794053, 0.575818986317779]
    goal: [76.53693676250776, 141.507371286128, 0.11241810683337983]
  - type: unicycle_first_order_0_sphere
    start: [53.29514062655889, 231.31315550774443, 1.6674460586692224]
    goal: [51.920492436650015, 122.6483146105271, 2.1555521711885337]
  - type: unicycle_first_order_0_sphere
    start: [113.74315134025956, 145.5677069577076, -0.8950570188325369]
    goal: [19.60044882485914, 224.26695039911124, -2.4719910560351495]
  - type: unicycle_first_order_0_sphere
    start: [1.0842763512322826, 122.16453817235232, 1.3415260864207603]
    goal: [179.5770283891321, 227.1876545643409, -1.224958409832539]
  - type: unicycle_first_order_0_sphere
    start: [62.27512849980872, 3.6439148113340614, -0.9128192653959144]
    goal: [108.14667648215885, 1.2458856093193498, -1.6482994741361627]
  - type: unicycle_first_order_0_sphere
    start: [228.19238867112784, 59.31837946406904, 1.725525525386777]
    goal: [207.2378590359163, 145.5567148702585, 2.733128510582274]
  - type: unicycle_first_order_0_sphere
    start: [8.815544495143596, 203.57503751951484, -0.3801776066927074]
    goal: [89.21690532502721, 214.72288427945833, 0.6639858154081897]
  - type: unicycle_first_order_0_sphere
    start: [228.4593762868128, 202.07480096273682, 1.761754216190167]
    goal: [118.31917745725637, 44.11044390583312, -1.8881040565274176]
  - type: unicycle_first_order_0_sphere
    start: [121.84668223214744, 75.78547986783397, 2.4205499551102996]
    goal: [81.48699056307032, 82.41224199644554, 0.8451320932406219]
  - type: unicycle_first_order_0_sphere
    start: [76.29142757676951, 137.44798068735503, -2.8094460552271765]
    goal: [124.70116725384392, 69.56109369476263, 0.9109706816398173]
  - type: unicycle_first_order_0_sphere
    start: [152.46214974506253, 101.2782376816712, -0.9979215809029811]
    goal: [152.69474948912693, 133.58546628479152, 1.0390195042955055]
  - type: unicycle_first_order_0_sphere
    start: [125.24783620380173, 157.26438584412216, -1.9108688598069257]
    goal: [192.0614324044661, 129.93390869874347, 2.4201978146644416]
  - type: unicycle_first_order_0_sphere
    start: [53.41891612057181, 6.810702332989323, -2.9450695346896567]
    goal: [12.073836697575038, 3.8432345272658957, 1.2003405765722057]
  - type: unicycle_first_order_0_sphere
    start: [156.75831587658837, 226.08629663621497, -0.6173064870119638]
    goal: [172.30566925402093, 132.28372883416148, -2.2835899879440102]
  - type: unicycle_first_order_0_sphere
    start: [80.09574490062847, 95.23727061108242, 0.788670800209502]
    goal: [30.491314815954492, 75.2744392417688, 2.6803096491732985]
  - type: unicycle_first_order_0_sphere
    start: [65.27777383140644, 100.9734968858669, -2.081547984358175]
    goal: [125.85833619383956, 9.245074963133332, 0.14251623679373893]
  - type: unicycle_first_order_0_sphere
    start: [50.75069649397888, 40.517323781336394, -1.191404372900843]
    goal: [34.169316485440575, 50.50843090504434, -0.21482118703784758]
  - type: unicycle_first_order_0_sphere
    start: [165.5361008434373, 2.842453072554471, -1.1613293467276975]
    goal: [90.59617081730303, 98.23039429243578, 0.3079210353726074]
  - type: unicycle_first_order_0_sphere
    start: [223.24648997478292, 58.04324076854802, -0.11607377445846456]
    goal: [89.07175421037444, 108.3340918347798, 0.5170742615528532]
  - type: unicycle_first_order_0_sphere
    start: [231.62495457517585, 222.57613192205022, -2.3982132170915444]
    goal: [22.9209330947831, 99.11534707657893, -1.1824216388665898]
  - type: unicycle_first_order_0_sphere
    start: [228.3449901557764, 129.2373888961451, -2.1305714694089404]
    goal: [38.04210933029458, 8.802239420109386, 2.288648166589266]
  - type: unicycle_first_order_0_sphere
    start: [126.80475166617889, 65.97940149105413, 1.697887623398083]
    goal: [204.72757034107232, 109.33989135212316, 1.132276302460868]
  - type: unicycle_first_order_0_sphere
    start: [114.19801213153887, 5.36677759681512, -1.2666957943324737]
    goal: [89.23992011142374, 80.53938167771635, -0.8230608071641528]
  - type: unicycle_first_order_0_sphere
    start: [25.22255717156444, 64.41676656132734, 2.3808309234445586]
    goal: [141.04013343316714, 151.5541707885895, 2.324612512990413]
  - type: unicycle_first_order_0_sphere
    start: [162.85889589520684, 23.061762730979723, -2.8017427002841377]
    goal: [159.07282665317396, 101.65980999853204, 3.047785731975524]
  - type: unicycle_first_order_0_sphere
    start: [203.89201350880757, 153.7065782895672, -2.4594928119564377]
    goal: [99.49836259292216, 144.7832690089991, -2.8633084093634884]
  - type: unicycle_first_order_0_sphere
    start: [173.46045442054827, 155.02376464829445, -1.2942689276970065]
    goal: [125.23254874203772, 146.21130480256525, -1.2312940640322172]
  - type: unicycle_first_order_0_sphere
    start: [56.61882564903228, 38.58790770563759, -2.5001680313629016]
    goal: [153.59613414668254, 148.834584661927, 0.1289371458204398]
  - type: unicycle_first_order_0_sphere
    start: [210.97007325830415, 110.88621354443383, 0.9059303279339677]
    goal: [44.52629889753565, 92.10599889334992, 2.9446429669369385]
  - type: unicycle_first_order_0_sphere
    start: [53.27479960618072, 147.8208245228462, 1.638127569191072]
    goal: [219.33174937276343, 212.0277403348446, 2.0841877528811734]
  - type: unicycle_first_order_0_sphere
    start: [127.83662226819406, 14.758458007489937, -2.1333477627703283]
    goal: [184.82719187959702, 91.83139445767719, -2.9374220746265456]
  - type: unicycle_first_order_0_sphere
    start: [179.8896306796742, 184.10835076119903, -0.024787585934872514]
    goal: [107.59754645805366, 215.79649635345984, 0.7318467173439069]
  - type: unicycle_first_order_0_sphere
    start: [48.483243515295555, 83.86054478370247, 3.140418646842443]
    goal: [175.49499936143127, 199.0413874947472, 3.1163541633337832]
  - type: unicycle_first_order_0_sphere
    start: [15.909495659571792, 128.9423162733647, 2.145728558869205]
    goal: [132.38391573391598, 49.56983457857764, 2.6592790053297586]
  - type: unicycle_first_order_0_sphere
    start: [167.52848746661184, 104.49090607345406, 0.5803021253181617]
    goal: [123.69685548964827, 218.26915565880822, 3.068321804246456]
  - type: unicycle_first_order_0_sphere
    start: [66.68112997153865, 80.45638406988182, -0.8984097995184368]
    goal: [115.14089528332526, 176.59816667085775, -2.8232953643161993]
  - type: unicycle_first_order_0_sphere
    start: [8.491450772156556, 148.2237775468399, -2.466336679146595]
    goal: [164.79315777454642, 80.86553730495896, 0.3964080774666936]
  - type: unicycle_first_order_0_sphere
    start: [92.6148206870646, 231.2770931237685, -0.03666103008237709]
    goal: [59.960867708071056, 190.60169642564375, -1.0138059961633505]
  - type: unicycle_first_order_0_sphere
    start: [86.55591362998712, 7.572604483731695, -1.8704058513399844]
    goal: [222.8117198487844, 83.8698803807609, 0.11413120801439769]
  - type: unicycle_first_order_0_sphere
    start: [84.01600287350018, 214.77806139029087, 0.580495160270591]
    goal: [183.67038545502572, 226.21766723808815, -2.536789642975917]
  - type: unicycle_first_order_0_sphere
    start: [153.1477739209809, 159.01371251734187, -2.3853384546279384]
    goal: [27.797415912771285, 87.3896514190179, -1.7004503889900202]
  - type: unicycle_first_order_0_sphere
    start: [125.11852543286972, 167.12661330197943, 2.1125749624887815]
    goal: [34.747485622998035, 119.62589166464998, -1.179437625869947]
  - type: unicycle_first_order_0_sphere
    start: [220.5982085374315, 129.08543613820996, 1.6314652641483827]
    goal: [207.6540807647914, 139.79396410272054, 0.3405714381712599]
  - type: unicycle_first_order_0_sphere
    start: [12.85378382710645, 205.29835239255775, -1.797605678816441]
    goal: [108.07313411072124, 129.26018123451766, -2.8519426902407607]
  - type: unicycle_first_order_0_sphere
    start: [18.79958682776714, 173.694847873703, -1.2137841250352]
    goal: [176.29408293980268, 220.33415084651617, 1.885732505039309]
  - type: unicycle_first_order_0_sphere
    start: [63.87756292289402, 66.5264915527326, 2.603361777857649]
    goal: [99.26968628954215, 68.85518567245798, 0.504307501614397]
  - type: unicycle_first_order_0_sphere
    start: [49.69066390155263, 220.45460984517095, 2.152232437544793]
    goal: [53.52864269562568, 164.20469685894, -0.1471331744824962]
  - type: unicycle_first_order_0_sphere
    start: [13.997004175668323, 126.30001587385013, 0.415975114048023]
    goal: [158.02246045987985, 226.81483581787734, -1.5279432221967701]
  - type: unicycle_first_order_0_sphere
    start: [108.00954960813173, 224.4962652068517, 2.727347156692997]
    goal: [157.20375300227292, 11.191724132062843, 1.1308409874225225]
  - type: unicycle_first_order_0_sphere
    start: [64.71251302696521, 146.5239841440396, 2.153197168792876]
    goal: [35.43761290896526, 50.5116159207513, -1.661057348639624]
  - type: unicycle_first_order_0_sphere
    start: [179.47364711440682, 120.96294629905455, -1.6184876995393012]
    goal: [120.83549943263037, 144.3235272155255, -2.660543858247954]
  - type: unicycle_first_order_0_sphere
    start: [224.7509521878845, 142.31018713772337, -2.904711343273894]
    goal: [19.436086903547448, 60.91767360698311, 2.266256863638077]
  - type: unicycle_first_order_0_sphere
    start: [127.73337553830805, 62.80809071714144, -1.5203839067718556]
    goal: [26.5064610438453, 56.40019297454253, 0.07966721807097965]
  - type: unicycle_first_order_0_sphere
    start: [51.380351662711185, 62.225375888662796, -0.9234100964295071]
    goal: [35.69683327751497, 52.49901077338348, 2.392210458694489]
  - type: unicycle_first_order_0_sphere
    start: [86.94010477872628, 74.10301078909377, -1.554797145014335]
    goal: [92.86460841212354, 213.21632817866848, -2.9716729356854223]
  - type: unicycle_first_order_0_sphere
    start: [203.9360499789398, 39.80321670093134, 0.5132287156262101]
    goal: [73.12017765258454, 59.42285772346444, 0.47375146554876757]
  - type: unicycle_first_order_0_sphere
    start: [209.83688676626343, 40.493955628846194, -3.1271348098269174]
    goal: [157.3300032682565, 135.06459894644465, 0.2801253771210135]
  - type: unicycle_first_order_0_sphere
    start: [179.29900010121094, 42.419041846300345, -0.5921444966711631]
    goal: [134.78309809363097, 126.77089223581423, -2.386406616304676]
  - type: unicycle_first_order_0_sphere
    start: [18.490223719342136, 154.72736450577906, -0.2334841224503985]
    goal: [57.89882491799206, 229.15017065755117, 0.05318876910548598]
  - type: unicycle_first_order_0_sphere
    start: [75.60631648879665, 72.04979011324409, 0.4101459813743853]
    goal: [53.15246900316535, 125.00431685702648, -0.9372951307272781]
  - type: unicycle_first_order_0_sphere
    start: [117.39651663704564, 189.0003967845074, 0.34582715312498147]
    goal: [228.6294972179078, 38.85996821720747, -0.6962828797826837]
  - type: unicycle_first_order_0_sphere
    start: [214.9825477709421, 76.35718548902095, -1.5070385171571958]
    goal: [93.93816668250643, 85.57739192908286, 1.7155054884343341]
  - type: unicycle_first_order_0_sphere
    start: [61.47472474691978, 85.96274507725583, 1.0006531452754128]
    goal: [52.57928915764905, 190.68584916073647, 0.4261154610659159]
  - type: unicycle_first_order_0_sphere
    start: [77.81874878349757, 39.92337318153716, 2.176816967832143]
    goal: [14.59663588525661, 64.47152196612704, 0.6871872288813403]
  - type: unicycle_first_order_0_sphere
    start: [228.25128417041125, 17.430671935438674, 2.6078858015756765]
    goal: [164.10456867683263, 76.85613158293118, 2.9929489473910564]
  - type: unicycle_first_order_0_sphere
    start: [66.19022907804643, 84.75998043358311, 0.3301377683956592]
    goal: [167.29766783195348, 71.4642404556072, -2.5394880407894056]
  - type: unicycle_first_order_0_sphere
    start: [99.78051766755195, 79.95780127399553, -1.6246318403752988]
    goal: [40.471296136900136, 220.38788931144313, -0.9072308256615842]
  - type: unicycle_first_order_0_sphere
    start: [116.51558963604174, 110.61780359069951, -1.82650669735862]
    goal: [212.67186553828114, 180.96672477110184, 3.044060114315669]
  - type: unicycle_first_order_0_sphere
    start: [131.3162438444439, 139.70931833041308, -2.1506358719013043]
    goal: [28.707894333865383, 211.20935030984293, 0.7508851985575191]
  - type: unicycle_first_order_0_sphere
    start: [104.9046416933985, 152.20726599937808, 2.6166664029981224]
    goal: [54.232877504691885, 229.09157910633388, -2.0658257172293255]
  - type: unicycle_first_order_0_sphere
    start: [109.04538641607829, 61.8133763352361, 0.36801906924111316]
    goal: [8.914262394171862, 232.1864711033276, -1.1682816617671092]
  - type: unicycle_first_order_0_sphere
    start: [124.90281082555559, 48.31612284072356, 2.290069664222905]
    goal: [73.05399596760732, 48.33312908436931, -0.12123981351884527]
  - type: unicycle_first_order_0_sphere
    start: [66.80231849311485, 173.08699171527596, -1.9648400996804207]
    goal: [67.61801714988934, 192.63964069137353, -1.8844369703910968]
  - type: unicycle_first_order_0_sphere
    start: [69.74531794355815, 203.00092536760312, 2.485855323681009]
    goal: [149.08818346731698, 184.4239642828401, -0.24107711819415245]
  - type: unicycle_first_order_0_sphere
    start: [167.00834614255183, 57.71443999045183, 0.5158745001493386]
    goal: [178.34730898770306, 176.20392785307538, 2.8124752061083456]
  - type: unicycle_first_order_0_sphere
    start: [192.78518242615556, 144.49190250125028, -2.3351347765705532]
    goal: [40.43159895261468, 140.30966904428067, -0.008682438585646324]
  - type: unicycle_first_order_0_sphere
    start: [17.520500848744216, 156.45581810633712, 0.6539293249335141]
    goal: [49.25262518224099, 33.336035532056854, 2.9236465016961226]
  - type: unicycle_first_order_0_sphere
    start: [111.17961629640526, 111.06371757367071, -2.1929556923454325]
    goal: [87.12085643626328, 205.35621757307067, -2.6421420244048295]
  - type: unicycle_first_order_0_sphere
    start: [128.96839541100002, 130.8019073254445, -2.6789709448257226]
    goal: [109.1877659499721, 72.17595271652327, 0.2995450413402585]
  - type: unicycle_first_order_0_sphere
    start: [94.70319529542796, 65.07848414240979, 1.785201624870579]
    goal: [10.376533149133078, 231.1565007991741, 0.31491995442198695]
  - type: unicycle_first_order_0_sphere
    start: [49.110890904768176, 124.65649942814993, 1.6553791692731936]
    goal: [168.20458890592562, 132.70367841976517, -1.1773542643492174]
  - type: unicycle_first_order_0_sphere
    start: [96.00993085518392, 135.59282623249044, 2.662248544940674]
    goal: [18.35498155769523, 183.38130073843539, -2.0310121355066126]
  - type: unicycle_first_order_0_sphere
    start: [24.945466103383104, 128.1784160129128, -0.4414999794828849]
    goal: [85.9102213795475, 90.39756377064896, 0.5606817084578486]
  - type: unicycle_first_order_0_sphere
    start: [89.58495495092396, 29.358391840393047, 2.4671196661273207]
    goal: [135.55553509629442, 152.77060386734516, 1.389580166350373]
  - type: unicycle_first_order_0_sphere
    start: [60.08106246177487, 101.33395830258351, -1.1925711641451977]
    goal: [206.47431653437408, 194.4195614477106, -3.113340860128973]
  - type: unicycle_first_order_0_sphere
    start: [83.31417099739716, 184.0193732905717, 1.6294153196360677]
    goal: [187.5640577103743, 62.3139200960734, -0.561797551741138]
  - type: unicycle_first_order_0_sphere
    start: [207.4286214069917, 192.58861737979063, -1.5973462422503268]
    goal: [13.623937414636787, 45.85483395168011, 2.2680943352808898]
  - type: unicycle_first_order_0_sphere
    start: [72.74013417207641, 92.14180230847806, 0.3364066058015527]
    goal: [105.87583577790922, 27.43912890430309, -0.9984552309956425]
  - type: unicycle_first_order_0_sphere
    start: [22.197225513397363, 19.78495439357775, 0.738740104221451]
    goal: [24.89460265284776, 166.9550743024588, -0.6254209071231829]
  - type: unicycle_first_order_0_sphere
    start: [36.429573968480646, 37.74474622373086, -2.435533472792108]
    goal: [217.0212136335514, 2.285816476376624, -2.4252404612830833]
  - type: unicycle_first_order_0_sphere
    start: [210.26615420940752, 45.35633411247248, 2.157238770359351]
    goal: [201.01951721612863, 12.722819788885776, -0.5365010611908545]
  - type: unicycle_first_order_0_sphere
    start: [48.74903214942097, 111.25799116221451, 0.19157529792108363]
    goal: [80.92936701235779, 113.66864744726898, 1.2208304194083732]
  - type: unicycle_first_order_0_sphere
    start: [35.6801463462082, 158.61160682420004, -0.03370185212697052]
    goal: [147.50412226538222, 211.98545377738387, 0.978466671990339]
  - type: unicycle_first_order_0_sphere
    start: [213.5771354264344, 18.841457908230726, -0.7550139976661603]
    goal: [197.97598164550664, 160.11235498190928, -2.675201948128581]
  - type: unicycle_first_order_0_sphere
    start: [50.41620805496885, 47.24512688372783, -2.916814193834114]
    goal: [6.651707472253862, 8.919517284887672, 2.228738305120845]
  - type: unicycle_first_order_0_sphere
    start: [76.73505796497533, 5.46808201950541, 1.370011758267621]
    goal: [140.79919504837514, 230.80741514662387, -2.522959770817729]
  - type: unicycle_first_order_0_sphere
    start: [163.2560865543967, 191.61163604466657, 1.014512219516619]
    goal: [47.4499781168483, 94.4611233686559, 3.0817247876702867]
  - type: unicycle_first_order_0_sphere
    start: [221.65521175695173, 20.693653759291507, -0.5384449122357924]
    goal: [219.50997351453674, 100.89102621270747, -0.04217775543729463]
  - type: unicycle_first_order_0_sphere
    start: [1.273311962533942, 230.7152119731953, -2.7192228794571385]
    goal: [60.581939385703805, 151.0920446819654, 1.0059744076081962]
  - type: unicycle_first_order_0_sphere
    start: [31.981629642467396, 158.59834621339192, -1.6138847351046488]
    goal: [169.696481395801, 222.84859033601035, -0.48189391269134285]
  - type: unicycle_first_order_0_sphere
    start: [200.10007327891444, 69.40987906424499, -0.2028215751771958]
    goal: [32.20962116555563, 65.66469397821405, 1.479985315091355]
  - type: unicycle_first_order_0_sphere
    start: [171.11442083144584, 185.51355744429492, 0.44152485855792456]
    goal: [17.160974745549872, 164.2067660156309, -1.887920248794023]
  - type: unicycle_first_order_0_sphere
    start: [184.37384494619883, 216.77917106184555, -2.0878718357561894]
    goal: [139.1901162457818, 18.50431089722704, -2.9054894049785203]
  - type: unicycle_first_order_0_sphere
    start: [118.88516176057999, 106.40742990955928, 2.284585958224735]
    goal: [117.63093037956867, 63.57237648571049, -2.910022809121213]
  - type: unicycle_first_order_0_sphere
    start: [169.52002022126266, 158.1958173749041, -2.353367972817623]
    goal: [99.6757028712455, 185.08270783216, 0.13362806054162313]
  - type: unicycle_first_order_0_sphere
    start: [55.87720579131062, 70.27008050024376, 1.785152067713411]
    goal: [165.59678596431021, 101.99548259435838, 2.9803653705281885]
  - type: unicycle_first_order_0_sphere
    start: [178.789105490789, 173.42414766502978, -0.961848286669317]
    goal: [52.58310180227863, 37.72465869234409, 0.6309607883552255]
  - type: unicycle_first_order_0_sphere
    start: [230.244454738818, 213.50590068342382, 0.21334931016975123]
    goal: [169.90712168352425, 168.5836112010215, 3.0254121875152444]
  - type: unicycle_first_order_0_sphere
    start: [100.09774716564878, 13.861461597926676, 1.8443532051490346]
    goal: [67.59507411156552, 142.255511438374, -2.5326740044074123]
  - type: unicycle_first_order_0_sphere
    start: [81.83835210806605, 232.10530965967376, -0.8590173419519429]
    goal: [34.22008158195433, 135.67952881468892, -1.3103664833380853]
  - type: unicycle_first_order_0_sphere
    start: [190.67092445548533, 94.40789723683179, -1.7056753292422004]
    goal: [7.397759108353773, 49.775278320683995, -2.438945145697022]
  - type: unicycle_first_order_0_sphere
    start: [165.25519222264143, 60.233035398012326, -2.85258791788596]
    goal: [91.92091265389257, 179.69171733177993, -1.5261593946816567]
  - type: unicycle_first_order_0_sphere
    start: [62.2405969579395, 134.44128871179205, 0.934951262703315]
    goal: [39.39655429030715, 188.05955817804139, -0.13034053471141105]
  - type: unicycle_first_order_0_sphere
    start: [231.76620100136645, 148.180817203568, 0.7252343331531317]
    goal: [68.09708660899047, 188.99586700700715, -2.995453663608341]
  - type: unicycle_first_order_0_sphere
    start: [228.39522813686122, 29.59316016014622, 0.118649328454699]
    goal: [65.98176576760719, 50.39296027302708, 1.672280314489404]
  - type: unicycle_first_order_0_sphere
    start: [74.42118741727772, 145.70742340639288, 0.49275002511104216]
    goal: [73.40611118610556, 30.35868146366933, -0.8447798092844909]
  - type: unicycle_first_order_0_sphere
    start: [154.71223343212284, 15.88400140645938, 3.104557074814161]
    goal: [162.0349192923015, 4.841568402789952, -2.841318887671365]
  - type: unicycle_first_order_0_sphere
    start: [59.87547695192886, 232.59208171966955, -3.0249749764280147]
    goal: [91.98459186178039, 114.50501907251571, 2.771012845921125]
  - type: unicycle_first_order_0_sphere
    start: [84.72823118558401, 150.3988545120707, -1.0189727219581375]
    goal: [126.5633927615697, 162.54474939061183, -1.818665223780359]
  - type: unicycle_first_order_0_sphere
    start: [121.62049094563952, 58.465172558645136, -0.9602278591323601]
    goal: [196.27918952465248, 151.93991707705004, -0.7388972510776037]
  - type: unicycle_first_order_0_sphere
    start: [124.2943761324574, 23.422451885904337, 1.7322906128508029]
    goal: [147.2863612728441, 92.81708230696628, 2.1378967778504183]
  - type: unicycle_first_order_0_sphere
    start: [65.92811669601208, 73.62988608565828, -0.19122046667134907]
    goal: [74.91181434482633, 9.031380967564184, -0.5413449625147955]
  - type: unicycle_first_order_0_sphere
    start: [39.23219957832671, 3.4299374924203745, -0.05454292336885658]
    goal: [75.96093806828003, 172.86031949550383, -2.2117898676464414]
  - type: unicycle_first_order_0_sphere
    start: [222.2553886941827, 182.82837844028424, 2.5336844557853198]
    goal: [41.142760402821025, 201.06500553265093, 0.8193359357112966]
  - type: unicycle_first_order_0_sphere
    start: [146.57426235906345, 164.08203586087757, -2.600732578445757]
    goal: [118.64949602241418, 27.756220964415828, -2.818269674119747]
  - type: unicycle_first_order_0_sphere
    start: [90.79892195652641, 40.36016131191014, 0.9474656402837898]
    goal: [184.57363095097097, 118.63062761638966, -0.21549047058626858]
  - type: unicycle_first_order_0_sphere
    start: [20.90481516348688, 124.12187232785901, 0.1450559246448231]
    goal: [228.88245257798678, 100.8709787656107, 0.8835021739388456]
  - type: unicycle_first_order_0_sphere
    start: [30.989551439241385, 26.748977645476568, 1.7748694399372038]
    goal: [145.2618534664819, 20.64544629932136, 0.27555968096235395]
  - type: unicycle_first_order_0_sphere
    start: [25.696149051715587, 182.1394821227077, -0.11592530298148152]
    goal: [60.899331427330054, 23.054176664934307, 0.9472205479491809]
  - type: unicycle_first_order_0_sphere
    start: [203.11100429693624, 196.06839574160023, 0.7006761541088968]
    goal: [224.5027935142811, 185.0636790324198, -2.779394587619825]
  - type: unicycle_first_order_0_sphere
    start: [227.96921625889365, 123.10502598977702, 0.09077038060720222]
    goal: [121.81649685699684, 187.52806845710595, 2.9049161132803745]
  - type: unicycle_first_order_0_sphere
    start: [189.91763024868715, 200.2124719279939, -3.083552676122705]
    goal: [64.71442898496758, 151.26600035609368, 2.616677863350173]
  - type: unicycle_first_order_0_sphere
    start: [159.94564048413562, 95.45692111998005, -0.8468339090162944]
    goal: [133.88424948169524, 14.849330893966135, -2.077374702727328]
  - type: unicycle_first_order_0_sphere
    start: [80.89052054413013, 87.28425153023235, 0.6850461908632814]
    goal: [114.21406833725564, 74.66672551953785, -0.3625184029030213]
  - type: unicycle_first_order_0_sphere
    start: [60.68041458004836, 156.47151038656213, 2.697267779299594]
    goal: [196.3517516666321, 154.70460916073006, -2.6630520306349976]
  - type: unicycle_first_order_0_sphere
    start: [152.28950354857736, 79.74050630764233, 2.4828217560634895]
    goal: [30.222094779910147, 9.191785006035728, -2.295632045405403]
  - type: unicycle_first_order_0_sphere
    start: [168.90768519890744, 164.37815599878778, -2.3392637826898577]
    goal: [8.111302528072, 7.629329557923289, -1.8919363377132412]
  - type: unicycle_first_order_0_sphere
    start: [2.2391631528523424, 142.05395943204928, -2.4143007075705185]
    goal: [224.66851245034596, 216.7765344315976, -2.401346638324447]
  - type: unicycle_first_order_0_sphere
    start: [117.17299616796711, 213.1433934733736, 2.0865914394768748]
    goal: [192.8089002522242, 68.2708998847057, 3.0637240320453207]
  - type: unicycle_first_order_0_sphere
    start: [57.41271027949199, 160.49499183302729, 0.4247950113205028]
    goal: [19.88636106794492, 13.728589090813289, -1.3658181697679042]
  - type: unicycle_first_order_0_sphere
    start: [81.32233831853874, 216.97716513499688, 0.010627741822083703]
    goal: [83.0804565644111, 84.9188603200044, -0.7682002951682891]
  - type: unicycle_first_order_0_sphere
    start: [4.2666912877602625, 224.0268941332169, -2.5186556907411157]
    goal: [47.26040706244035, 25.84008652943884, 1.908506851825531]
  - type: unicycle_first_order_0_sphere
    start: [193.89197251240458, 184.19699552328046, 2.8490064606708856]
    goal: [10.465598295223014, 94.8112494733426, -0.2565538712625046]
  - type: unicycle_first_order_0_sphere
    start: [71.06626002385673, 95.93475870809196, -1.1818834292926212]
    goal: [55.769755617335626, 95.60298623369171, -2.9133537781735344]
  - type: unicycle_first_order_0_sphere
    start: [90.70230239548427, 38.35547241834247, 2.7109597739331104]
    goal: [209.74663615038625, 209.84540314896137, 1.5498609380321708]
  - type: unicycle_first_order_0_sphere
    start: [98.79187746487071, 131.15872281891765, -1.1389058911896561]
    goal: [3.0330547935666323, 94.04883419868564, 1.0554700455019406]
  - type: unicycle_first_order_0_sphere
    start: [78.00017848612617, 225.96830948348028, -0.006042562413517416]
    goal: [53.635466804048384, 158.30110300966507, -0.6678287335577733]
  - type: unicycle_first_order_0_sphere
    start: [165.96567057958003, 216.14114531336708, -0.26975608320091915]
    goal: [201.39700156188624, 187.74041943477994, -1.9719740595985993]
  - type: unicycle_first_order_0_sphere
    start: [60.344198694263824, 182.43548959461205, 1.1805914442661054]
    goal: [82.12793501474364, 112.43841220487333, -0.1939872310296744]
  - type: unicycle_first_order_0_sphere
    start: [53.79212995257315, 68.63402704759032, 1.3422528730290635]
    goal: [13.4396428524061, 97.04193514257672, -2.488388917799126]
  - type: unicycle_first_order_0_sphere
    start: [147.61830599626214, 21.268923045980284, 2.620055570657434]
    goal: [186.89439298693378, 68.93180077331701, 2.6202883498296945]
  - type: unicycle_first_order_0_sphere
    start: [21.18829972057982, 167.9962241568627, -2.02578212558841]
    goal: [94.16859348197575, 82.66223630700311, -2.8969463608708805]
  - type: unicycle_first_order_0_sphere
    start: [148.9968445601011, 211.47460871400077, 2.1363002730963077]
    goal: [97.21275484788966, 115.88896157933225, 1.451649907560328]
  - type: unicycle_first_order_0_sphere
    start: [228.9140586396546, 205.46439199030004, -0.48760886756649313]
    goal: [9.426059265622522, 15.609418024903277, 0.9053426435166463]
  - type: unicycle_first_order_0_sphere
    start: [15.230743254585752, 97.97631875436596, -2.2138221112244505]
    goal: [70.59188401830855, 149.34364554459734, -0.24250779467013217]
  - type: unicycle_first_order_0_sphere
    start: [174.80399923259287, 190.61820738214956, -0.8496949679341559]
    goal: [54.39762277633134, 154.30512643284962, 0.8249792783270617]
  - type: unicycle_first_order_0_sphere
    start: [139.4336887272737, 186.15676458216473, -0.6979885276327402]
    goal: [83.41320371624069, 100.50438685043976, -2.746704894454472]
  - type: unicycle_first_order_0_sphere
    start: [2.928316495993188, 204.75594131341447, 2.736690925013363]
    goal: [60.4800961399299, 162.89306727588962, -1.5436867492713675]
  - type: unicycle_first_order_0_sphere
    start: [223.04598567011476, 114.38308641471819, -0.035781433696673304]
    goal: [221.663967367976, 207.95418214579615, 0.785838393681813]
  - type: unicycle_first_order_0_sphere
    start: [223.5246024518584, 195.53067358365578, 3.0024947200288867]
    goal: [207.54413586854182, 33.14810935329958, -2.2899108820643534]
  - type: unicycle_first_order_0_sphere
    start: [70.84603005506933, 114.225483756631, -1.910136246994228]
    goal: [140.46423245121923, 99.26125308525836, 1.4936195804314467]
  - type: unicycle_first_order_0_sphere
    start: [182.03866332262385, 90.05982653477216, 0.3531773533909197]
    goal: [203.46738804644446, 131.0241967057419, -1.578941057307461]
  - type: unicycle_first_order_0_sphere
    start: [189.56487791201738, 144.79581355888556, 1.9443839550030484]
    goal: [52.43463089042495, 74.60893410163021, -0.9264526624727072]
  - type: unicycle_first_order_0_sphere
    start: [227.9752625600219, 111.5578452893775, -2.640937255730272]
    goal: [17.55614312941076, 150.08712990241077, 2.8879149454982587]
  - type: unicycle_first_order_0_sphere
    start: [16.851016522459354, 117.27817460960091, -2.198147199015252]
    goal: [126.90003718539486, 64.5428573226703, 2.5829709961118636]
  - type: unicycle_first_order_0_sphere
    start: [59.6624197858677, 36.18664641594359, 2.0525064883090582]
    goal: [166.36337875229572, 69.98921126078457, -0.4529661250108141]
  - type: unicycle_first_order_0_sphere
    start: [211.73540233975484, 93.02388696338048, 2.705507597437327]
    goal: [4.092233510569837, 115.30029830978478, -0.6160572890203451]
  - type: unicycle_first_order_0_sphere
    start: [85.42051075234284, 134.87561886379515, -0.7632155573789352]
    goal: [224.75748015124267, 95.44856350114428, -0.5177084067724786]
  - type: unicycle_first_order_0_sphere
    start: [107.51852703381604, 0.7418407288363228, 2.372044191036764]
    goal: [136.94939381736174, 94.33121640788208, 2.1100366890675355]
  - type: unicycle_first_order_0_sphere
    start: [171.02100984322652, 76.69162112254558, -1.8325278331925605]
    goal: [147.77594480939817, 46.259927291637595, 1.271768649106507]
  - type: unicycle_first_order_0_sphere
    start: [47.035607775667444, 147.3543905023273, -2.2710460416547544]
    goal: [229.5314066924604, 190.9471064797227, 1.5012837894421045]
  - type: unicycle_first_order_0_sphere
    start: [127.5480765788859, 24.571685517073377, -0.6781271973739567]
    goal: [196.7825176450029, 37.93784309550932, 1.6701412080318105]
  - type: unicycle_first_order_0_sphere
    start: [207.12644300751472, 108.28540380534726, -2.7135769948114796]
    goal: [166.07543124142148, 105.45797084223602, 0.11028139370022139]
  - type: unicycle_first_order_0_sphere
    start: [80.03139260597301, 102.64614163327272, 0.12663993704599497]
    goal: [3.9528415192728144, 88.10398971752727, -2.4437054728086745]
  - type: unicycle_first_order_0_sphere
    start: [229.40586431353032, 117.34760096418682, 0.39535505284413697]
    goal: [182.81441176320982, 184.82808053729582, -0.7531731440607747]
