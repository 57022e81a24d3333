// rule_parser
