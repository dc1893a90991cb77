# The plugin contract tests (tests/plugins/contract.h): the product of the modalities'
# distributions does not depend on their order.
order_independent: true
