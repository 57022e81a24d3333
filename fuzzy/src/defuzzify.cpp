// defuzzify
