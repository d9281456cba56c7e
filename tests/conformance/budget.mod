! max_instructions = 1000
MODULE BudgetArea
    PROC main()
        VAR num i := 0;
        TPWrite "looping";
        WHILE TRUE DO
            i := i + 1;
        ENDWHILE
    ENDPROC
ENDMODULE
