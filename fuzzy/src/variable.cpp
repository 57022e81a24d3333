// variable
